#include "speed_bench.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "noise_runs.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"
#include "process_memory.h"
#include "statistics.h"

namespace obscal::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double maxRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kB on Linux
}

double cpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

// Per-call times of one timed feed, in seconds, in stream order.
struct FeedTiming {
  std::vector<double> plain;    // calls that created no keyframe
  std::vector<double> updates;  // calls that created exactly one keyframe
  std::vector<double> solves;   // the updates that also solved and marginalised
  std::vector<bool> update_solved;
  double initialisation = 0.0;
  std::size_t initialisation_keyframes = 0;
  double estimate = 0.0;
  double wall = 0.0;  // whole feed plus the final estimate()
  double cpu = 0.0;
  std::size_t heap_before = 0, heap_peak = 0;  // bytes, heap sampled every kHeapSampleCalls calls
  CalibrationEstimate result;
};

constexpr std::size_t kHeapSampleCalls = 64;  // mallinfo2 costs microseconds: not on every call

// Feeds the log with the engine's replay, timing each add call: the time from the end of one
// `after_each` to the next is the call (plus the replay's loop step, nanoseconds).
FeedTiming timedFeed(const CalibratorOptions& options, const MeasurementLog& log) {
  FeedTiming t;
  t.heap_before = t.heap_peak = heapInUseBytes();
  std::size_t calls = 0;
  Calibrator calibrator(options);
  const double cpu_start = cpuSeconds();
  const Clock::time_point start = Clock::now();
  std::size_t keyframes = 0, marginalized = 0;
  Clock::time_point call_start = Clock::now();
  replay(log, calibrator, [&](const ReplayProgress&) {
    const double dt = seconds(call_start, Clock::now());
    if (++calls % kHeapSampleCalls == 0 || dt > 1e-3) t.heap_peak = std::max(t.heap_peak, heapInUseBytes());
    const std::size_t created = calibrator.counts().keyframes - keyframes;
    const bool solved = calibrator.counts().marginalized != marginalized;
    if (created == 0) {
      t.plain.push_back(dt);
    } else if (created == 1) {
      t.updates.push_back(dt);
      t.update_solved.push_back(solved);
      if (solved) t.solves.push_back(dt);
    } else {
      t.initialisation += dt;
      t.initialisation_keyframes += created;
    }
    keyframes = calibrator.counts().keyframes;
    marginalized = calibrator.counts().marginalized;
    call_start = Clock::now();
  });
  const Clock::time_point before_estimate = Clock::now();
  t.result = calibrator.estimate();
  const Clock::time_point end = Clock::now();
  t.estimate = seconds(before_estimate, end);
  t.heap_peak = std::max(t.heap_peak, heapInUseBytes());
  t.wall = seconds(start, end);
  t.cpu = cpuSeconds() - cpu_start;
  return t;
}

test::CalibrationCase speedCase(double duration_s) {
  test::CalibrationCase c;  // general motion, 100 Hz odometry, 20 Hz global poses, the tests' noise
  c.duration_s = duration_s;
  return c;
}

void latencyTable(double duration_s) {
  const test::CalibrationCase c = speedCase(duration_s);
  const simulation::SimulatedData data = test::simulateCase(c);
  const MeasurementLog log = test::measurementLog(c, data);
  std::printf("\nUpdate latency, %.0f s of data (%zu odometry, %zu global poses), times in ms\n", duration_s,
              data.local_poses.size(), data.global_poses.size());
  std::printf("%7s %8s %9s %9s %9s %9s %10s %10s %10s %11s\n", "window", "updates", "median", "p99", "max", "mean",
              "solve med", "other add", "init call", "estimate()");
  for (std::size_t window : {20, 50, 100}) {
    CalibratorOptions options = test::optionsFor(c);
    options.window_keyframes = window;
    const FeedTiming t = timedFeed(options, log);
    std::printf("%7zu %8zu %9.3f %9.3f %9.3f %9.3f %10.2f %10.4f %10.1f %11.2f\n", window, t.updates.size(),
                1e3 * quantile(t.updates, 0.5), 1e3 * quantile(t.updates, 0.99),
                1e3 * quantile(t.updates, 1.0), 1e3 * mean(t.updates), 1e3 * quantile(t.solves, 0.5),
                1e3 * quantile(t.plain, 0.5), 1e3 * t.initialisation, 1e3 * t.estimate);
  }
  std::printf("  update: the add call creating a keyframe; every window/2 updates one of them also solves and\n"
              "  marginalises (solve med). mean = amortised cost per global measurement. other add: median of the\n"
              "  calls creating no keyframe. init call: the one call that initialises and builds the buffered keyframes.\n");
}

// Median and mean of the updates in [begin, end) of the run, as fractions of its length.
struct Slice {
  double median = 0.0, mean = 0.0, solve_median = 0.0;
};
Slice slice(const FeedTiming& t, double begin, double end) {
  const std::size_t n = t.updates.size();
  std::vector<double> updates, solves;
  for (std::size_t i = static_cast<std::size_t>(begin * n); i < static_cast<std::size_t>(end * n); ++i) {
    updates.push_back(t.updates[i]);
    if (t.update_solved[i]) solves.push_back(t.updates[i]);
  }
  return {quantile(updates, 0.5), bench::mean(updates), quantile(solves, 0.5)};
}

// The part of a solve that depends on all data so far rather than on the window: the calibrator's
// gate classifies the motion of every keyframe since the start (classifyMotion, then the analytic
// null directions) at every solve. Timed here on the keyframes' true motion samples.
void gateGrowth(const test::CalibrationCase& c, const simulation::SimulatedData& data) {
  std::vector<MotionSample> samples;
  for (const simulation::GlobalPoseSample& g : data.global_poses) {
    const simulation::KinematicState s = data.motion.stateAt(g.t_c_ns, c.tau_bc_s);
    samples.push_back({g.t_c_ns, s.T_ab, {s.omega_ba_b, s.v_ba_b()}});
  }
  const CalibratorOptions options = test::optionsFor(c);
  const MotionTolerances tolerances{options.tolerances.rotation_rad, options.tolerances.translation_m};
  std::printf("  motion classification + null directions over all keyframes so far (done at every solve):");
  for (double fraction : {0.2, 1.0}) {
    const std::vector<MotionSample> part(samples.begin(),
                                         samples.begin() + static_cast<std::ptrdiff_t>(fraction * samples.size()));
    const Clock::time_point a = Clock::now();
    constexpr int kRepetitions = 5;
    volatile std::size_t sink = 0;  // keeps the calls from being optimised away
    for (int r = 0; r < kRepetitions; ++r) sink = sink + globalPoseNullDirections(part, classifyMotion(part, tolerances)).size();
    std::printf(" %zu keyframes %.2f ms;", part.size(), 1e3 * seconds(a, Clock::now()) / kRepetitions);
  }
  std::printf("\n");
}

void throughputTable(double duration_s) {
  const test::CalibrationCase c = speedCase(duration_s);
  const simulation::SimulatedData data = test::simulateCase(c);
  const CalibratorOptions options = test::optionsFor(c);  // default window: 100 keyframes
  const MeasurementLog log = test::measurementLog(c, data);
  // Return the heap that earlier sections freed to the kernel, so that the calibrator's allocations
  // (transient ones inside a solve included) raise the peak instead of reusing resident pages.
  malloc_trim(0);
  const bool reset = resetPeakRss();
  const long rss_before_kb = statusKb("VmRSS");
  const FeedTiming t = timedFeed(options, log);
  const long peak_kb = statusKb("VmHWM");

  std::printf("\nThroughput: %.0f s of 100 Hz odometry + 20 Hz global poses, window %zu, single-threaded solver\n",
              duration_s, options.window_keyframes);
  std::printf("  feed + final estimate(): wall %.2f s, CPU %.2f s -> %.0fx real time (wall), %.0fx (CPU)\n", t.wall,
              t.cpu, duration_s / t.wall, duration_s / t.cpu);
  std::printf("  aim 100x real time on one core: %s\n", duration_s / t.wall >= 100.0 ? "met" : "MISSED");
  std::printf("  result valid %s, %zu keyframes, %zu marginalised\n", t.result.valid ? "yes" : "no",
              t.result.counts.keyframes, t.result.counts.marginalized);
  // What a user's run costs: the same data with the defaults, so also the split-half check and,
  // when the whole recording's noise levels differ from the first 10 s's, a second calibration.
  const FeedTiming defaults = timedFeed(CalibratorOptions{}, log);
  const bool adopted = defaults.result.status.find("noise levels of all") != std::string::npos &&
                       defaults.result.status.find("not used") == std::string::npos;
  std::printf("  the same with the defaults (noise levels from the data, the split-half check): wall %.2f s, CPU\n"
              "  %.2f s -> %.0fx real time (wall), %.0fx (CPU); whole-recording levels %s\n",
              defaults.wall, defaults.cpu, duration_s / defaults.wall, duration_s / defaults.cpu,
              adopted ? "adopted (calibrated again and checked under them)" : "not adopted");
  std::printf("\nPeak memory: VmHWM %.1f MB (%s), %.1f MB resident before the feed with the simulated data\n"
              "  loaded; process lifetime peak (ru_maxrss) %.1f MB. Heap in use by the calibrator (mallinfo2, sampled\n"
              "  every %zu calls and after every call over 1 ms): peak %.2f MB above the %.1f MB before the feed.\n",
              peak_kb / 1024.0, reset ? "reset before the feed" : "NOT resettable: lifetime peak",
              rss_before_kb / 1024.0, maxRssMb(), kHeapSampleCalls,
              static_cast<double>(t.heap_peak - t.heap_before) / 1048576.0,
              static_cast<double>(t.heap_before) / 1048576.0);

  const Slice first = slice(t, 0.0, 0.2), last = slice(t, 0.8, 1.0);
  std::printf("\nFlatness: updates in the first vs the last 20 %% of the run (ms)\n");
  std::printf("%-22s %12s %12s %10s\n", "", "first 20%", "last 20%", "last/first");
  std::printf("%-22s %12.3f %12.3f %10.2f\n", "median update", 1e3 * first.median, 1e3 * last.median,
              last.median / first.median);
  std::printf("%-22s %12.3f %12.3f %10.2f\n", "mean update (amort.)", 1e3 * first.mean, 1e3 * last.mean,
              last.mean / first.mean);
  std::printf("%-22s %12.3f %12.3f %10.2f\n", "median solving update", 1e3 * first.solve_median,
              1e3 * last.solve_median, last.solve_median / first.solve_median);
  // 10 %: about the scatter of repeated runs on this shared machine.
  std::printf("  flat (last/first <= 1.1 for the amortised mean): %s\n", last.mean / first.mean <= 1.1 ? "yes" : "NO");
  std::printf("  median solving update per tenth of the run (ms):");
  for (int d = 0; d < 10; ++d) std::printf(" %.2f", 1e3 * slice(t, 0.1 * d, 0.1 * (d + 1)).solve_median);
  std::printf("\n");
  gateGrowth(c, data);
}

}  // namespace

void runSpeedBench(double latency_duration_s, double throughput_duration_s) {
  std::printf("\n=== Speed (steady_clock; shared machine: compare numbers of the same run)\n");
  latencyTable(latency_duration_s);
  throughputTable(throughput_duration_s);
}

}  // namespace obscal::bench
