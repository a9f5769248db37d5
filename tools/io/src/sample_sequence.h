// Shared bookkeeping of the readers: invalid-line policy and time ordering of the samples.
#pragma once

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "obscal/io/input_error.h"
#include "obscal/io/pose_files.h"

namespace obscal::io::detail {

// Records an invalid line: throws unless invalid lines are skipped.
inline void rejectLine(const std::string& source, std::size_t line, const std::string& why, const ReadOptions& options,
                       ReadReport& report) {
  if (!options.skip_invalid_lines) throw InputError(source, line, why);
  ++report.invalid_lines;
  if (report.issues.size() < ReadReport::kMaxIssues) report.issues.push_back({line, why});
}

// Sorts by stamp (stable, so equal stamps keep file order), drops duplicated stamps, and enforces
// the limits of ReadOptions. `stampOf(sample)` returns the sample's Timestamp.
template <typename Sample, typename StampOf>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, const ReadOptions& options,
                     ReadReport& report, StampOf stampOf) {
  if (report.invalid_lines > 0 &&
      static_cast<double>(report.invalid_lines) > options.max_invalid_fraction * static_cast<double>(report.data_lines)) {
    std::ostringstream msg;
    msg << report.invalid_lines << " of " << report.data_lines << " data lines are invalid (more than "
        << 100.0 * options.max_invalid_fraction << " %); first at line " << report.issues.front().line << ": "
        << report.issues.front().message;
    throw InputError(source, 0, msg.str());
  }
  if (samples.empty()) throw InputError(source, 0, "no valid samples in the file");

  for (std::size_t k = 1; k < samples.size(); ++k) {
    if (stampOf(samples[k]) < stampOf(samples[k - 1])) ++report.out_of_order;
  }
  if (static_cast<double>(report.out_of_order) > options.max_disorder_fraction * static_cast<double>(samples.size())) {
    std::ostringstream msg;
    msg << report.out_of_order << " of " << samples.size()
        << " samples are out of time order; is the first column the timestamp?";
    throw InputError(source, 0, msg.str());
  }
  std::stable_sort(samples.begin(), samples.end(),
                   [&](const Sample& a, const Sample& b) { return stampOf(a) < stampOf(b); });
  const auto last = std::unique(samples.begin(), samples.end(),
                                [&](const Sample& a, const Sample& b) { return stampOf(a) == stampOf(b); });
  report.duplicate_stamps = static_cast<std::size_t>(samples.end() - last);
  samples.erase(last, samples.end());
  report.accepted = samples.size();
}

template <typename Sample>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, const ReadOptions& options,
                     ReadReport& report) {
  finalizeSamples(source, samples, options, report, [](const Sample& s) { return s.t_ns; });
}

}  // namespace obscal::io::detail
