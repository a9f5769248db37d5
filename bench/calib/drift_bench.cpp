#include "drift_bench.h"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <vector>

#include "drift_bound.h"
#include "noise_runs.h"
#include "obscal/io/pose_files.h"
#include "opencv_hand_eye.h"
#include "relative_motion_fit.h"
#include "statistics.h"

namespace obscal::bench {
namespace {

struct Group {
  const char* name;
  int offset;
  int size;
  const char* unit;
  double scale;  // printed = SI * scale
};
const std::array<Group, 3> kGroups = {{{"rotation", 0, 3, "mrad", 1e3},
                                       {"translation", 3, 3, "mm", 1e3},
                                       {"time offset", 6, 1, "ms", 1e3}}};

// RMS of |e| over runs, e a group's error vector.
struct RmsNorm {
  double sum_sq = 0.0;
  int n = 0;
  void add(const Eigen::VectorXd& e) {
    sum_sq += e.squaredNorm();
    ++n;
  }
  double value() const { return n > 0 ? std::sqrt(sum_sq / n) : std::numeric_limits<double>::quiet_NaN(); }
};

struct CaseResult {
  std::array<RmsNorm, 3> obscal;       // per group
  int walk_about_a_point = 0;          // runs whose levels turn the walk about a fixed point (D117)
  Vector7d mean_error = Vector7d::Zero();
  std::array<double, 3> crb{};         // sqrt(trace) of the bound's group block
  std::array<double, 3> reported{};    // mean over runs of sqrt(trace) of the reported covariance
  std::array<double, 7> axis_ratio{};  // RMSE / CRB per axis
  double mean_nees = 0.0;
  NoiseLevels noise;                   // mean over the valid runs of the levels the calibrator used
  std::array<RmsNorm, 2> baseline;     // rotation, translation
  std::array<std::array<RmsNorm, 2>, 5> opencv;
  int invalid = 0, runs = 0;
};

SE3 extrinsicFromPoses(const std::vector<StampedPose>& local_T_ab, const SE3& T_oa,
                       const std::vector<simulation::GlobalPoseSample>& global, double tau_s) {
  std::vector<StampedPose> local, world;
  for (const StampedPose& p : local_T_ab) local.push_back({p.t_ns, T_oa * p.T_ab});
  for (const simulation::GlobalPoseSample& g : global) world.push_back({g.t_c_ns, g.T_ac});
  return test::relativeMotionFit(Trajectory(std::move(local)), Trajectory(std::move(world)), tau_s);
}

CaseResult runCase(const test::DriftCase& d, int runs, int first_seed, int pairs) {
  const test::CalibrationCase& c = d.base;
  const simulation::SimulatedData first = test::simulateDriftRun(d, 1);
  const Matrix7d bound = test::driftCramerRaoBound(d, first.motion, first.global_poses);
  CaseResult out;
  out.runs = runs;
  std::vector<Vector7d> errors;
  std::vector<double> nees;
  for (int r = 0; r < runs; ++r) {
    const simulation::SimulatedData data = test::simulateDriftRun(d, static_cast<std::uint32_t>(first_seed + r));
    const CalibrationEstimate e = runCalibrator(c, test::driftRunOptions(), data);
    if (!e.valid || e.covariance.rows() != 7 || !e.covariance.allFinite()) {
      ++out.invalid;
    } else {
      const Vector7d error = calibrationError(e, c);
      errors.push_back(error);
      out.noise.local_rotation_rad_per_sqrt_s += e.noise.local_rotation_rad_per_sqrt_s;
      out.noise.local_translation_m_per_sqrt_s += e.noise.local_translation_m_per_sqrt_s;
      out.noise.global_rotation_rad += e.noise.global_rotation_rad;
      out.noise.global_translation_m += e.noise.global_translation_m;
      if (e.noise.world_drift_centre_a) ++out.walk_about_a_point;
      nees.push_back(error.dot(e.covariance.ldlt().solve(error)));
      for (std::size_t g = 0; g < kGroups.size(); ++g) {
        const Group& k = kGroups[g];
        out.obscal[g].add(error.segment(k.offset, k.size));
        out.reported[g] += std::sqrt(e.covariance.block(k.offset, k.offset, k.size, k.size).trace()) / runs;
      }
    }
    const SE3 fit = extrinsicFromPoses(data.local_poses, c.T_oa, data.global_poses, c.tau_bc_s);
    out.baseline[0].add((fit.rotation() * c.T_bc.rotation().inverse()).Log());
    out.baseline[1].add(fit.translation() - c.T_bc.translation());
    const HandEyePairs p = makePairs(c, data, pairs, c.tau_bc_s);
    for (std::size_t m = 0; m < kHandEyeMethods.size(); ++m) {
      const SE3 T = handEye(p, kHandEyeMethods[m].id);
      out.opencv[m][0].add((T.rotation() * c.T_bc.rotation().inverse()).Log());
      out.opencv[m][1].add(T.translation() - c.T_bc.translation());
    }
  }
  for (std::size_t g = 0; g < kGroups.size(); ++g) {
    out.crb[g] = std::sqrt(bound.block(kGroups[g].offset, kGroups[g].offset, kGroups[g].size, kGroups[g].size).trace());
  }
  for (int i = 0; i < 7; ++i) {
    double sum = 0.0;
    for (const Vector7d& e : errors) sum += e(i) * e(i);
    out.axis_ratio[static_cast<std::size_t>(i)] =
        std::sqrt(sum / std::max<std::size_t>(1, errors.size())) / std::sqrt(bound(i, i));
  }
  out.mean_nees = mean(nees);
  for (const Vector7d& e : errors) out.mean_error += e / static_cast<double>(errors.size());
  const double valid = static_cast<double>(std::max<std::size_t>(1, errors.size()));
  out.noise.local_rotation_rad_per_sqrt_s /= valid;
  out.noise.local_translation_m_per_sqrt_s /= valid;
  out.noise.global_rotation_rad /= valid;
  out.noise.global_translation_m /= valid;
  return out;
}

const char* verdict(bool met) { return met ? "met" : "MISSED"; }

void printCase(const test::DriftCase& d, const CaseResult& r, double seconds) {
  const double runs = static_cast<double>(r.runs - r.invalid);
  std::printf("\n--- %s: %d runs (%d invalid), %.0f s each, %.0f s wall\n", d.name.c_str(), r.runs, r.invalid,
              d.base.duration_s, seconds);
  std::printf("%-12s %6s %12s %12s %8s %12s %10s %20s\n", "group", "unit", "obscal RMSE", "CRB", "ratio",
              "reported sd", "|bias|", "per-axis ratios");
  bool within = true;
  for (std::size_t g = 0; g < kGroups.size(); ++g) {
    const Group& k = kGroups[g];
    const double ratio = r.obscal[g].value() / r.crb[g];
    std::printf("%-12s %6s %12.4f %12.4f %8.2f %12.4f %10.4f  ", k.name, k.unit, k.scale * r.obscal[g].value(),
                k.scale * r.crb[g], ratio, k.scale * r.reported[g] * r.runs / std::max(1, r.runs - r.invalid),
                k.scale * r.mean_error.segment(k.offset, k.size).norm());
    for (int i = 0; i < k.size; ++i) {
      const double axis = r.axis_ratio[static_cast<std::size_t>(k.offset + i)];
      within = within && axis <= 1.2;
      std::printf(" %.2f", axis);
    }
    std::printf("\n");
  }
  const double lo = chiSquareQuantile(7.0 * runs, -kZ975) / runs, hi = chiSquareQuantile(7.0 * runs, kZ975) / runs;
  const bool inside = r.mean_nees >= lo && r.mean_nees <= hi;
  std::printf("  mean NEES (7 dof) %.2f, 95 %% band of the mean over %.0f runs [%.2f, %.2f]: %s\n", r.mean_nees, runs,
              lo, hi, inside ? "inside" : "OUTSIDE");
  std::printf("  noise levels from the data (mean): odometry walk %.3g rad/sqrt(s), %.3g m/sqrt(s); global white\n"
              "  %.3g rad, %.3g m; the walk about a fixed point of the global world in %d of %d valid runs, about\n"
              "  the body in the others\n",
              r.noise.local_rotation_rad_per_sqrt_s, r.noise.local_translation_m_per_sqrt_s, r.noise.global_rotation_rad,
              r.noise.global_translation_m, r.walk_about_a_point, r.runs - r.invalid);
  std::printf("  RMS |error|         %14s %14s\n", "rot [mrad]", "trans [mm]");
  std::printf("  obscal              %14.4f %14.4f\n", 1e3 * r.obscal[0].value(), 1e3 * r.obscal[1].value());
  std::printf("  relative-motion fit %14.4f %14.4f\n", 1e3 * r.baseline[0].value(), 1e3 * r.baseline[1].value());
  std::size_t best_rotation = 0, best_translation = 0;
  for (std::size_t m = 0; m < kHandEyeMethods.size(); ++m) {
    std::printf("  OpenCV %-12s %14.4f %14.4f\n", kHandEyeMethods[m].name, 1e3 * r.opencv[m][0].value(),
                1e3 * r.opencv[m][1].value());
    if (r.opencv[m][0].value() < r.opencv[best_rotation][0].value()) best_rotation = m;
    if (r.opencv[m][1].value() < r.opencv[best_translation][1].value()) best_translation = m;
  }
  std::printf("  OpenCV best: rotation %s %.4f mrad, translation %s %.4f mm\n", kHandEyeMethods[best_rotation].name,
              1e3 * r.opencv[best_rotation][0].value(), kHandEyeMethods[best_translation].name,
              1e3 * r.opencv[best_translation][1].value());
  const bool never_worse = r.obscal[0].value() <= r.baseline[0].value() && r.obscal[1].value() <= r.baseline[1].value();
  std::printf("  aims: RMSE <= 1.2 x CRB on every axis: %s; NEES inside its band: %s; never worse than the\n"
              "  relative-motion fit: %s\n",
              verdict(within), verdict(inside), verdict(never_worse));
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void runDriftBench(int runs, int first_seed, double duration_s, int pairs, const std::string& only) {
  std::printf("\n=== Drift robustness: %d Monte Carlo runs per case (noise and drift seeds %d..%d) on one general\n"
              "    motion (seed 1), tau 30 ms, odometry 100 Hz (white 0.2 mrad / 0.5 mm), global 20 Hz (white 2 mrad /\n"
              "    5 mm); the calibrator's defaults (noise levels from the data); CRB of the true noise and drift;\n"
              "    baselines given the true time offset (%d pose pairs for OpenCV)\n",
              runs, first_seed, first_seed + runs - 1, pairs);
  for (const test::DriftCase& d : test::driftCases(duration_s)) {
    if (only != "all" && d.name.compare(0, only.size(), only) != 0) continue;
    const auto start = std::chrono::steady_clock::now();
    const CaseResult r = runCase(d, runs, first_seed, pairs);
    printCase(d, r, secondsSince(start));
  }
}

namespace {

// obscal with its defaults and the relative-motion fit on one real recording whose extrinsic
// rotation is the identity.
void compareOnRecording(const char* title, const std::string& local_file, const std::string& global_file) {
  std::printf("\n=== %s, identity rotation expected\n", title);
  if (!std::filesystem::exists(local_file) || !std::filesystem::exists(global_file)) {
    std::printf("  skipped: %s or %s missing (--data-dir)\n", local_file.c_str(), global_file.c_str());
    return;
  }
  io::ReadOptions read;
  read.skip_invalid_lines = true;  // the VIO file repeats 4 stamps with different poses
  const std::vector<StampedPose> local = io::readPoseFile(local_file, io::PoseFileFormat::kAuto, read);
  const std::vector<StampedPose> global = io::readPoseFile(global_file, io::PoseFileFormat::kAuto, read);

  const auto start = std::chrono::steady_clock::now();
  Calibrator calibrator(CalibratorOptions{});  // what obscal_calibrate does with no options
  std::size_t j = 0;
  for (const StampedPose& l : local) {
    for (; j < global.size() && global[j].t_ns < l.t_ns; ++j) calibrator.addGlobalPose(global[j].t_ns, global[j].T_ab);
    calibrator.addLocalPose(l.t_ns, l.T_ab);
  }
  for (; j < global.size(); ++j) calibrator.addGlobalPose(global[j].t_ns, global[j].T_ab);
  const CalibrationEstimate e = calibrator.estimate();
  const double wall = secondsSince(start);
  const double obscal_deg = e.T_bc.rotation().Log().norm() * 180.0 / M_PI;
  std::printf("  obscal (defaults): %s, rotation %.3f deg from identity, sigma", e.valid ? "valid" : "INVALID",
              obscal_deg);
  for (int i = 0; i < 3; ++i) std::printf(" %.3f", std::sqrt(e.covariance(i, i)) * 180.0 / M_PI);
  std::printf(" deg, rotation %s; translation (%.1f, %.1f, %.1f) cm; tau %.2f ms; %.1f s\n",
              e.parameters.empty() ? "?" : (e.parameters[0].trusted ? "trusted" : "untrusted"),
              100 * e.T_bc.translation().x(), 100 * e.T_bc.translation().y(), 100 * e.T_bc.translation().z(),
              1e3 * e.tau_bc_s, wall);
  const Trajectory local_trajectory(local), global_trajectory(global);
  double best_baseline = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& horizons : std::vector<std::vector<double>>{{0.5, 1.0, 2.0}, {0.5}, {1.0}, {2.0}}) {
    const SE3 fit = test::relativeMotionFit(local_trajectory, global_trajectory, 0.0, horizons);
    const double deg = fit.rotation().Log().norm() * 180.0 / M_PI;
    best_baseline = std::min(best_baseline, deg);
    std::printf("  relative-motion fit, increments of");
    for (double h : horizons) std::printf(" %.1f", h);
    std::printf(" s: rotation %.3f deg, translation (%.1f, %.1f, %.1f) cm\n", deg, 100 * fit.translation().x(),
                100 * fit.translation().y(), 100 * fit.translation().z());
  }
  std::printf("  aim obscal rotation error <= the best relative-motion fit's: %s\n",
              verdict(e.valid && obscal_deg <= best_baseline));
}

}  // namespace

void runV102Comparison(const std::string& data_dir) {
  compareOnRecording("EuRoC V1_02: VIO (local) against the Vicon ground truth (global)", data_dir + "/evo/V102.txt",
                     data_dir + "/evo/V102_groundtruth.csv");
  compareOnRecording("TUM fr1/xyz: RGB-D SLAM (local) against the motion-capture ground truth (global)",
                     data_dir + "/evo/freiburg1_xyz-rgbdslam.txt", data_dir + "/evo/freiburg1_xyz-groundtruth.txt");
}

}  // namespace obscal::bench
