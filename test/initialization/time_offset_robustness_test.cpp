// Time-offset initialisation on the inputs that fooled it (issue 10 item 5, issue 11 items 2 and 6):
// phone streams with irregular and duplicated stamps whose clocks are 107.74 s apart and which share
// 66 s, less than half of either stream; a peak at a bound of the range; a stray stamp far from the
// rest; infinite bounds; stamps near the end of the int64 nanosecond range.
//
// Tolerances: the phone case must land within 5 ms (the requirement; the estimate has
// 0.1-0.3 ms of error here; the old code, which required an overlap of half the shorter span (70 s,
// more than the 66 s shared), returned a chance peak (103.22 s at NCC 0.44 for seed 1 in
// [100, 115]) or refused ("correlation too low", or "peak ambiguous" for +-600 s)). Irregular stamps must not
// move the estimate by more than 0.25 ms from the same motion sampled regularly, noise-free, and the
// regular one must be within 0.25 ms of the truth (measured: 0.05 ms and 0.005 ms; the old code,
// interpolating across gaps, moved it by 2-4 ms and its grid parabola was 0.8 ms off).
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/initialization/time_offset.h"
#include "phone_streams.h"

namespace obscal {
namespace {

using test::PhoneCase;

struct Pair {
  Trajectory local, global;
};

Pair trajectories(const PhoneCase& c, unsigned seed) {
  const test::PhoneStreams raw = test::makePhoneStreams(c, seed);
  return {Trajectory(test::keepFirstOfEachStamp(raw.local)), Trajectory(test::keepFirstOfEachStamp(raw.global))};
}

TimeOffsetSearch range(double min_s, double max_s) {
  TimeOffsetSearch s;
  s.min_s = min_s;
  s.max_s = max_s;
  return s;
}

double elapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

constexpr double kPhoneTolerance = 5e-3;

TEST(TimeOffsetRobustnessTest, PhoneCaseWithinFiveMilliseconds) {
  const PhoneCase phone;
  for (unsigned seed : {1u, 2u, 3u}) {
    const test::PhoneStreams raw = test::makePhoneStreams(phone, seed);
    const double duplicated = 1.0 - static_cast<double>(test::keepFirstOfEachStamp(raw.local).size()) /
                                        static_cast<double>(raw.local.size());
    EXPECT_NEAR(duplicated, 0.13 / 1.13, 0.02) << "share of duplicated lines in the simulated file";
    const Pair p = trajectories(phone, seed);
    for (const TimeOffsetSearch& search : {range(100.0, 115.0), range(-600.0, 600.0)}) {
      const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(p.local, p.global, search);
      ASSERT_TRUE(e.ok) << e.reason;
      EXPECT_NEAR(e.tau_bc_s, phone.tau_bc_s, kPhoneTolerance) << e.reason;
      EXPECT_GT(e.correlation, 0.99) << e.reason;
      EXPECT_EQ(e.peak_bound, SearchBound::kNone);
      ASSERT_TRUE(e.peak.has_value());
      EXPECT_DOUBLE_EQ(e.peak->tau_bc_s, e.tau_bc_s);
      // The overlap actually used: at most the 66 s the streams share, less the gaps.
      EXPECT_LE(e.peak->overlap_s, 66.0);
      EXPECT_GT(e.peak->overlap_s, 40.0);
      std::cout << "[ measured ] seed " << seed << ", search [" << search.min_s << ", " << search.max_s
                << "] s: tau error " << (e.tau_bc_s - phone.tau_bc_s) * 1e3 << " ms; " << e.reason << "\n";
    }
  }
}

TEST(TimeOffsetRobustnessTest, IrregularAndDuplicatedStampsDoNotBias) {
  PhoneCase regular;
  regular.irregular = false;
  regular.duplicate_fraction = 0.0;
  regular.rotation_noise_rad = 0.0;
  regular.position_noise_m = 0.0;
  PhoneCase irregular = regular;
  irregular.irregular = true;
  irregular.gap_probability = 0.01;  // a gap every 3 s on average
  irregular.duplicate_fraction = 0.13;
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const Pair r = trajectories(regular, seed), i = trajectories(irregular, seed);
    const TimeOffsetEstimate er = estimateTimeOffsetFromRotationRates(r.local, r.global, range(100.0, 115.0));
    const TimeOffsetEstimate ei = estimateTimeOffsetFromRotationRates(i.local, i.global, range(100.0, 115.0));
    ASSERT_TRUE(er.ok) << er.reason;
    ASSERT_TRUE(ei.ok) << ei.reason;
    EXPECT_NEAR(ei.tau_bc_s, er.tau_bc_s, 0.25e-3) << "irregular: " << ei.reason << "\nregular: " << er.reason;
    EXPECT_NEAR(er.tau_bc_s, regular.tau_bc_s, 0.25e-3) << er.reason;
    std::cout << "[ measured ] seed " << seed << ": regular " << (er.tau_bc_s - regular.tau_bc_s) * 1e3
              << " ms, irregular with gaps and duplicates " << (ei.tau_bc_s - regular.tau_bc_s) * 1e3 << " ms\n";
  }
}

TEST(TimeOffsetRobustnessTest, PeakAtBoundIsReportedAndStaysInRange) {
  const PhoneCase phone;
  const Pair p = trajectories(phone, 5);
  struct Case {
    TimeOffsetSearch search;
    SearchBound bound;
  };
  for (const Case& c : {Case{range(100.0, 107.0), SearchBound::kUpper}, Case{range(108.5, 115.0), SearchBound::kLower}}) {
    const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(p.local, p.global, c.search);
    EXPECT_FALSE(e.ok) << e.reason;
    EXPECT_EQ(e.refusal, TimeOffsetRefusal::kPeakAtBound) << e.reason;
    EXPECT_EQ(e.peak_bound, c.bound) << e.reason;
    EXPECT_NE(e.reason.find("edge of the search range"), std::string::npos) << e.reason;
    EXPECT_GE(e.tau_bc_s, c.search.min_s);
    EXPECT_LE(e.tau_bc_s, c.search.max_s);
    const double bound = c.bound == SearchBound::kLower ? c.search.min_s : c.search.max_s;
    EXPECT_DOUBLE_EQ(e.tau_bc_s, bound) << e.reason;
    // The correlation is highest beyond the bound, near the truth, and the curve shows it.
    ASSERT_TRUE(e.peak.has_value());
    EXPECT_NEAR(e.peak->tau_bc_s, phone.tau_bc_s, 0.05) << e.reason;
    ASSERT_FALSE(e.coarse_curve.empty());
    EXPECT_TRUE(c.bound == SearchBound::kLower ? e.coarse_curve.front().tau_bc_s < c.search.min_s
                                               : e.coarse_curve.back().tau_bc_s > c.search.max_s);
  }
}

TEST(TimeOffsetRobustnessTest, ReportsCurvePeakAndRunnerUp) {
  const PhoneCase phone;
  const Pair p = trajectories(phone, 6);
  const TimeOffsetSearch search = range(-600.0, 600.0);
  const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(p.local, p.global, search);
  ASSERT_TRUE(e.ok) << e.reason;
  ASSERT_TRUE(e.peak && e.runner_up);
  EXPECT_GT(e.peak->ncc, e.runner_up->ncc + 0.1);
  EXPECT_GT(std::abs(e.runner_up->tau_bc_s - e.peak->tau_bc_s), e.coarse_resolution_s);
  // The curve: increasing tau on the coarse grid, within the range and where the streams overlap.
  ASSERT_GT(e.coarse_curve.size(), 100u);
  EXPECT_GT(e.coarse_resolution_s, e.resolution_s);
  const CorrelationPoint* best = &e.coarse_curve.front();
  for (std::size_t k = 1; k < e.coarse_curve.size(); ++k) {
    EXPECT_GT(e.coarse_curve[k].tau_bc_s, e.coarse_curve[k - 1].tau_bc_s);
    EXPECT_GE(e.coarse_curve[k].overlap_s, search.min_overlap_s);
    if (e.coarse_curve[k].ncc > best->ncc) best = &e.coarse_curve[k];
  }
  EXPECT_NEAR(best->tau_bc_s, phone.tau_bc_s, e.coarse_resolution_s);
  // It spans every shift at which the streams overlap by min_overlap_s: local [0, 140] s and global
  // [74, 214] s of body time overlap by 5 s for tau in [-101.3, 168.7] s.
  EXPECT_LT(e.coarse_curve.front().tau_bc_s, -99.0);
  EXPECT_GT(e.coarse_curve.back().tau_bc_s, 166.0);
}

// What a streaming caller holds when the raw stamps first overlap by 10 s (the calibrator's
// trigger): local body times [0, 10.6] s, global [100, 118.4] s, so no shift near the truth overlaps
// them at all. A search must refuse (and say whether more data can help), not return a chance peak:
// the old code returned chance peaks there (9.84 s at NCC 0.55 in the default phone case).
TEST(TimeOffsetRobustnessTest, FirstSecondsOfAStreamAreNoEstimate) {
  PhoneCase phone;
  phone.local_duration_s = 180.0;
  phone.global_first_body_s = 100.0;
  phone.global_duration_s = 66.0;
  for (unsigned seed : {11u, 12u, 13u}) {
    const test::PhoneStreams raw = test::makePhoneStreams(phone, seed);
    auto head = [](const std::vector<StampedPose>& poses, double seconds) {
      std::vector<StampedPose> out;
      for (const StampedPose& p : test::keepFirstOfEachStamp(poses)) {
        if (toSeconds(p.t_ns - poses.front().t_ns) <= seconds) out.push_back(p);
      }
      return Trajectory(out);
    };
    const Trajectory local = head(raw.local, 10.6), global = head(raw.global, 18.4);
    const TimeOffsetEstimate narrow = estimateTimeOffsetFromRotationRates(local, global, range(100.0, 115.0));
    EXPECT_FALSE(narrow.ok) << narrow.reason;
    EXPECT_EQ(narrow.refusal, TimeOffsetRefusal::kOverlapTooShort) << narrow.reason;
    const TimeOffsetEstimate wide = estimateTimeOffsetFromRotationRates(local, global, range(-600.0, 600.0));
    EXPECT_FALSE(wide.ok) << wide.reason;
    EXPECT_TRUE(wide.refusal == TimeOffsetRefusal::kEvidenceTooWeak ||
                wide.refusal == TimeOffsetRefusal::kPeakAmbiguous)
        << wide.reason;
    std::cout << "[ measured ] seed " << seed << ": " << wide.reason << "\n";
  }
}

// A valid stream plus one line stamped 1.0 s while the rest is at 1.7e9 s: the old code built a grid
// over the whole span (8 GB, or std::bad_alloc). The stray stamp is not part of the usable span.
TEST(TimeOffsetRobustnessTest, StrayStampDoesNotGrowTheGrid) {
  const PhoneCase phone;
  test::PhoneStreams raw = test::makePhoneStreams(phone, 7);
  std::vector<StampedPose> local = test::keepFirstOfEachStamp(raw.local);
  std::vector<StampedPose> global = test::keepFirstOfEachStamp(raw.global);
  local.insert(local.begin(), StampedPose{fromSeconds(1.0), local.front().T_ab});
  global.insert(global.begin(), StampedPose{fromSeconds(1.0), global.front().T_ab});
  const Trajectory stray_local(local), stray_global(global);
  for (const TimeOffsetSearch& search : {range(100.0, 115.0), range(-600.0, 600.0), range(-1e10, 1e10)}) {
    const auto start = std::chrono::steady_clock::now();
    const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(stray_local, stray_global, search);
    const double ms = elapsedMs(start);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.tau_bc_s, phone.tau_bc_s, kPhoneTolerance) << e.reason;
    EXPECT_LT(ms, 2000.0);
    std::cout << "[ measured ] stray stamp at 1.0 s, search [" << search.min_s << ", " << search.max_s << "] s: "
              << ms << " ms, tau error " << (e.tau_bc_s - phone.tau_bc_s) * 1e3 << " ms\n";
  }
}

// A stray stretch long enough to be usable (0.5 s at 1.0 s) with a search range that reaches it:
// the grid would cover 1.7e9 s, so the search is refused with the reason instead of allocated.
TEST(TimeOffsetRobustnessTest, HugeGridIsRefusedQuickly) {
  const PhoneCase phone;
  test::PhoneStreams raw = test::makePhoneStreams(phone, 8);
  std::vector<StampedPose> global = test::keepFirstOfEachStamp(raw.global);
  std::vector<StampedPose> stray;
  for (int k = 0; k < 16; ++k) stray.push_back({fromSeconds(1.0 + k / 30.0), global[static_cast<std::size_t>(k)].T_ab});
  global.insert(global.begin(), stray.begin(), stray.end());
  const Trajectory local(test::keepFirstOfEachStamp(raw.local)), stray_global(global);
  const auto start = std::chrono::steady_clock::now();
  const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(local, stray_global, range(-1e10, 1e10));
  const double ms = elapsedMs(start);
  EXPECT_FALSE(e.ok);
  EXPECT_EQ(e.refusal, TimeOffsetRefusal::kSearchTooLarge) << e.reason;
  EXPECT_NE(e.reason.find("search too large"), std::string::npos) << e.reason;
  EXPECT_LT(ms, 1000.0);
  std::cout << "[ measured ] refused in " << ms << " ms: " << e.reason << "\n";
  // The range the user means is searched normally.
  const TimeOffsetEstimate narrow = estimateTimeOffsetFromRotationRates(local, stray_global, range(100.0, 115.0));
  ASSERT_TRUE(narrow.ok) << narrow.reason;
  EXPECT_NEAR(narrow.tau_bc_s, phone.tau_bc_s, kPhoneTolerance);
}

TEST(TimeOffsetRobustnessTest, NonFiniteBoundsAreRejected) {
  const Pair p = trajectories(PhoneCase{}, 9);
  const double inf = std::numeric_limits<double>::infinity();
  for (const TimeOffsetSearch& search : {range(-inf, inf), range(0.0, inf), range(-inf, 0.0)}) {
    try {
      estimateTimeOffsetFromRotationRates(p.local, p.global, search);
      ADD_FAILURE() << "no exception for [" << search.min_s << ", " << search.max_s << "]";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
    }
  }
}

// Stamps ending 100 s before INT64_MAX ns (9.22e9 s), and a global clock at 0 s against a local one
// near the end of the range: differences of stamps and shifted grid times must neither overflow nor
// lose the offset. (Run under -fsanitize=undefined to check the first part.)
// Stamps as late as Trajectory accepts (kMaxPlausibleStampNs, +-4.3e9 s): the search's arithmetic on
// them (differences, grids, lags) must not overflow.
TEST(TimeOffsetRobustnessTest, StampsNearTheLargestAcceptedStampDoNotOverflow) {
  PhoneCase late;
  late.epoch_ns = kMaxPlausibleStampNs - fromSeconds(late.local_duration_s + 200.0);
  const Pair p = trajectories(late, 10);
  for (const TimeOffsetSearch& search : {range(100.0, 115.0), range(-1e300, 1e300)}) {
    const TimeOffsetEstimate e = estimateTimeOffsetFromRotationRates(p.local, p.global, search);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.tau_bc_s, late.tau_bc_s, kPhoneTolerance) << e.reason;
  }

  // Global clock near 0 s, local near 4.3e9 s: tau_bc is about 4.3e9 s.
  const test::PhoneStreams raw = test::makePhoneStreams(late, 10);
  std::vector<StampedPose> global = test::keepFirstOfEachStamp(raw.global);
  const Timestamp shift = global.front().t_ns;
  for (StampedPose& g : global) g.t_ns -= shift;
  const double tau = late.tau_bc_s + toSeconds(shift);
  const TimeOffsetEstimate e =
      estimateTimeOffsetFromRotationRates(p.local, Trajectory(global), range(-1e10, 1e10));
  ASSERT_TRUE(e.ok) << e.reason;
  // A double holds 4.3e9 s to 1e-6 s.
  EXPECT_NEAR(e.tau_bc_s, tau, kPhoneTolerance) << e.reason;
}

}  // namespace
}  // namespace obscal
