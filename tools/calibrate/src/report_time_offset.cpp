#include "report_time_offset.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "obscal/core/errors.h"

namespace obscal::tools {

std::optional<TimeOffsetEstimate> searchTimeOffset(const LoadedInput& input, const CalibratorOptions& options,
                                                   std::string& why_not) {
  if (!options.initialise_from_data) {
    why_not = "--no-initialisation: the time offset was not searched (it starts at the prior)";
    return std::nullopt;
  }
  TimeOffsetSearch search;
  search.min_s = options.time_offset_search_min_s;
  search.max_s = options.time_offset_search_max_s;
  // The calibrator initialises once initialisation_duration_s of the streams overlap, from what it
  // holds then: both streams up to that stamp.
  const Timestamp first_global = input.position_sensor ? input.global_positions.front().t_ns : input.global_poses.front().t_ns;
  const Timestamp end = std::max(input.local.front().t_ns, first_global) + fromSeconds(options.initialisation_duration_s);
  std::vector<StampedPose> local_part, global_part;
  std::vector<StampedPosition> positions_part;
  for (const StampedPose& p : input.local) if (p.t_ns <= end) local_part.push_back(p);
  for (const StampedPose& p : input.global_poses) if (p.t_ns <= end) global_part.push_back(p);
  for (const StampedPosition& p : input.global_positions) if (p.t_ns <= end) positions_part.push_back(p);
  try {
    const Trajectory local(local_part);
    if (input.position_sensor) return estimateTimeOffsetFromSpeeds(local, positions_part, search);
    return estimateTimeOffsetFromRotationRates(local, Trajectory(global_part), search);
  } catch (const Error& e) {
    why_not = std::string("the time-offset search failed: ") + e.what();
    return std::nullopt;
  }
}

std::optional<report::CorrelationCurve> timeOffsetCurve(const TimeOffsetEstimate& search, bool position_sensor,
                                                        std::string& why_not) {
  // Wire the curve here once TimeOffsetEstimate carries it (calib/initialization/time_offset.h):
  // fill report::CorrelationCurve {tau_s, ncc, chosen_tau_s, chosen_ncc, runner_up_*} and return it.
  char peak[160];
  std::snprintf(peak, sizeof(peak), "tau_bc = %.4g ms, NCC %.3g", 1e3 * search.tau_bc_s, search.correlation);
  why_not = std::string("the time-offset search (") + (position_sensor ? "speed" : "rotation-rate") +
            " cross-correlation, calib/initialization) does not expose its correlation curve yet. Its result on the "
            "calibrator's initialisation data (the first seconds of overlap): " + (search.ok ? "accepted, " : "refused, ") + peak + " (" + search.reason + ")";
  return std::nullopt;
}

}  // namespace obscal::tools
