// Shared bookkeeping of the readers: invalid-line policy and time ordering of the samples.
#pragma once

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <utility>

#include "obscal/core/time.h"
#include <string>
#include <vector>

#include "obscal/io/input_error.h"
#include "obscal/io/imu_files.h"
#include "obscal/io/pose_files.h"
#include "obscal/io/text_table.h"

namespace obscal::io::detail {

// Records an invalid line: throws unless invalid lines are skipped.
inline void rejectLine(const std::string& source, std::size_t line, const std::string& why, const ReadOptions& options,
                       ReadReport& report) {
  if (!options.skip_invalid_lines) throw InputError(source, line, why);
  ++report.invalid_lines;
  if (report.issues.size() < ReadReport::kMaxIssues) report.issues.push_back({line, why});
}

// Whether two samples with the same stamp carry the same value (then one is a harmless duplicate;
// otherwise they conflict). Exact comparison: a duplicated line parses to the same numbers.
inline bool sameSampleValue(const StampedPose& a, const StampedPose& b) {
  return a.T_ab.translation() == b.T_ab.translation() && a.T_ab.rotation().matrix() == b.T_ab.rotation().matrix();
}
inline bool sameSampleValue(const StampedPosition& a, const StampedPosition& b) { return a.r == b.r; }
inline bool sameSampleValue(const ImuReading& a, const ImuReading& b) { return a.gyro == b.gyro && a.accel == b.accel; }

// Notes (in report.notes) how many lines have more than `used` fields: their extra columns are ignored.
inline void noteExtraColumns(const TextTable& table, std::size_t used, ReadReport& report) {
  std::size_t lines = 0, most = 0;
  for (const TextLine& line : table.lines) {
    if (line.fields.size() > used) ++lines, most = std::max(most, line.fields.size());
  }
  if (lines > 0) {
    report.notes.push_back(std::to_string(lines) + " lines have more than " + std::to_string(used) + " columns (up to " +
                           std::to_string(most) + "); the extra columns were ignored");
  }
}

// A sample separated from the largest group of stamps by more than this gap is a stray stamp (one
// line at 1.0 s among stamps at 1.7e9 s): a grid or buffer sized over the whole span would be huge.
constexpr Timestamp kStrayStampGapNs = 86'400LL * kNanosecondsPerSecond;

// Rejects (rejectLine: throws, or skips and counts) the samples outside the largest group of stamps
// whose consecutive gaps are at most kStrayStampGapNs. `lines[k]` is the line of samples[k] (empty:
// bag messages, named by their index). Samples and lines must be sorted by stamp.
template <typename Sample, typename StampOf>
void rejectStrayStamps(const std::string& source, std::vector<Sample>& samples, std::vector<std::size_t>& lines,
                       const ReadOptions& options, ReadReport& report, StampOf stampOf) {
  if (samples.size() < 2) return;
  std::size_t best_begin = 0, best_end = 0;  // [begin, end) of the largest group
  for (std::size_t begin = 0, k = 1; k <= samples.size(); ++k) {
    if (k == samples.size() || saturatingSub(stampOf(samples[k]), stampOf(samples[k - 1])) > kStrayStampGapNs) {
      if (k - begin > best_end - best_begin) best_begin = begin, best_end = k;
      begin = k;
    }
  }
  if (best_begin == 0 && best_end == samples.size()) return;
  const Timestamp first = stampOf(samples[best_begin]);
  const Timestamp last = stampOf(samples[best_end - 1]);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k >= best_begin && k < best_end) continue;
    std::ostringstream why;
    why.precision(3);
    why << std::fixed << "stray stamp " << toSeconds(stampOf(samples[k])) << " s: more than a day away from the "
        << best_end - best_begin << " samples spanning [" << toSeconds(first) << ", " << toSeconds(last)
        << "] s (skip it with --skip-invalid)";
    rejectLine(source, lines.empty() ? 0 : lines[k], lines.empty() ? "sample " + std::to_string(k + 1) + ": " + why.str() : why.str(),
               options, report);
  }
  samples.erase(samples.begin() + static_cast<long>(best_end), samples.end());
  samples.erase(samples.begin(), samples.begin() + static_cast<long>(best_begin));
  if (!lines.empty()) {
    lines.erase(lines.begin() + static_cast<long>(best_end), lines.end());
    lines.erase(lines.begin(), lines.begin() + static_cast<long>(best_begin));
  }
}

// Sorts by stamp (stable, so equal stamps keep file order; out-of-order samples counted), rejects
// stray stamps (rejectStrayStamps), drops repeats of a stamp with the same value (counted) and
// rejects (rejectLine) a repeat with a different value naming both lines, and enforces the limits
// of ReadOptions. `stampOf(sample)` returns the sample's Timestamp, `sameValue(a, b)` whether two
// samples carry the same value; `lines` the line of each sample (may be empty).
template <typename Sample, typename StampOf, typename SameValue>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, std::vector<std::size_t> lines,
                     const ReadOptions& options, ReadReport& report, StampOf stampOf, SameValue sameValue) {
  if (!samples.empty()) {
    for (std::size_t k = 1; k < samples.size(); ++k) {
      if (stampOf(samples[k]) < stampOf(samples[k - 1])) ++report.out_of_order;
    }
    // Sort samples and their lines together.
    std::vector<std::size_t> order(samples.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return stampOf(samples[a]) < stampOf(samples[b]); });
    std::vector<Sample> sorted;
    sorted.reserve(samples.size());
    std::vector<std::size_t> sorted_lines;
    for (std::size_t k : order) {
      sorted.push_back(samples[k]);
      if (!lines.empty()) sorted_lines.push_back(lines[k]);
    }
    samples.swap(sorted);
    lines.swap(sorted_lines);
    rejectStrayStamps(source, samples, lines, options, report, stampOf);
    // Equal stamps: an identical repeat is dropped and counted; a different value conflicts.
    std::vector<Sample> unique;
    std::vector<std::size_t> unique_lines;
    unique.reserve(samples.size());
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (!unique.empty() && stampOf(samples[k]) == stampOf(unique.back())) {
        if (sameValue(samples[k], unique.back())) {
          ++report.duplicate_stamps;
        } else {
          std::ostringstream why;
          why.precision(9);
          why << std::fixed << "stamp " << toSeconds(stampOf(samples[k])) << " s is also on "
              << (lines.empty() ? "an earlier sample" : "line " + std::to_string(unique_lines.back()))
              << " with a different value (a conflicting duplicate; --skip-invalid keeps the first)";
          rejectLine(source, lines.empty() ? 0 : lines[k], why.str(), options, report);
          ++report.conflicting_duplicates;
        }
        continue;
      }
      unique.push_back(samples[k]);
      if (!lines.empty()) unique_lines.push_back(lines[k]);
    }
    samples.swap(unique);
  }
  // The limit guards against a file of another format; repeated stamps (phone and logger clocks of
  // coarse resolution repeat them often) are well-formed lines and do not count towards it.
  const std::size_t malformed = report.invalid_lines - report.conflicting_duplicates;
  if (malformed > 0 &&
      static_cast<double>(malformed) > options.max_invalid_fraction * static_cast<double>(report.data_lines)) {
    std::ostringstream msg;
    msg << malformed << " of " << report.data_lines << " data lines are invalid (more than "
        << 100.0 * options.max_invalid_fraction << " %); first at line " << report.issues.front().line << ": "
        << report.issues.front().message;
    throw InputError(source, 0, msg.str());
  }
  if (samples.empty()) throw InputError(source, 0, "no valid samples in the file");

  if (static_cast<double>(report.out_of_order) > options.max_disorder_fraction * static_cast<double>(samples.size())) {
    std::ostringstream msg;
    msg << report.out_of_order << " of " << samples.size()
        << " samples are out of time order; is the first column the timestamp?";
    throw InputError(source, 0, msg.str());
  }
  report.accepted = samples.size();
}

template <typename Sample, typename StampOf, typename SameValue>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, const ReadOptions& options,
                     ReadReport& report, StampOf stampOf, SameValue sameValue) {
  finalizeSamples(source, samples, {}, options, report, stampOf, sameValue);
}

template <typename Sample>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, const ReadOptions& options,
                     ReadReport& report) {
  finalizeSamples(source, samples, {}, options, report, [](const Sample& s) { return s.t_ns; },
                  [](const Sample& a, const Sample& b) { return sameSampleValue(a, b); });
}

template <typename Sample>
void finalizeSamples(const std::string& source, std::vector<Sample>& samples, std::vector<std::size_t> lines,
                     const ReadOptions& options, ReadReport& report) {
  finalizeSamples(source, samples, std::move(lines), options, report, [](const Sample& s) { return s.t_ns; },
                  [](const Sample& a, const Sample& b) { return sameSampleValue(a, b); });
}

}  // namespace obscal::io::detail
