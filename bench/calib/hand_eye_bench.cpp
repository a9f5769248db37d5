#include "hand_eye_bench.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "noise_runs.h"
#include "opencv_hand_eye.h"

namespace obscal::bench {
namespace {

void checkMapping(int pairs) {
  test::CalibrationCase c;
  c.tau_bc_s = 0.0;
  c.local_rotation_sigma_rad = c.local_position_sigma_m = 0.0;
  c.global_rotation_sigma_rad = c.global_position_sigma_m = 0.0;
  const HandEyePairs p = makePairs(c, test::simulateCase(c), pairs);
  std::printf("\nMapping check: noise-free, tau = 0, %zu pairs (every method should recover T_bc to ~1e-6)\n",
              p.R_gripper2base.size());
  std::printf("%-12s %16s %16s\n", "method", "rotation [rad]", "translation [m]");
  for (const HandEyeMethod& m : kHandEyeMethods) {
    const ExtrinsicError e = extrinsicError(handEye(p, m.id), c.T_bc);
    std::printf("%-12s %16.2e %16.2e\n", m.name, e.rotation, e.translation);
  }
}

struct Rms {
  double rotation_sq = 0.0, translation_sq = 0.0;
  int n = 0;
  void add(const ExtrinsicError& e) {
    rotation_sq += e.rotation * e.rotation;
    translation_sq += e.translation * e.translation;
    ++n;
  }
  double rotation() const { return std::sqrt(rotation_sq / std::max(1, n)); }
  double translation() const { return std::sqrt(translation_sq / std::max(1, n)); }
};

}  // namespace

void runHandEyeBench(int runs, int pairs) {
  std::printf("\n=== Hand-eye comparison: OpenCV calibrateHandEye (%d pose pairs, stamps paired naively) vs obscal\n",
              pairs);
  checkMapping(pairs);
  const std::array<double, 3> offsets = {0.0, 0.020, 0.050};  // the aims concern the first two
  bool never_worse_at_0 = true, three_times_at_20 = true;
  for (std::size_t o = 0; o < offsets.size(); ++o) {
    const double tau = offsets[o];
    Rms ours;
    std::array<Rms, kHandEyeMethods.size()> theirs;
    for (int r = 0; r < runs; ++r) {
      test::CalibrationCase c;  // general motion, 40 s, the tests' noise; motion and noise from the seed
      c.tau_bc_s = tau;
      c.seed = static_cast<std::uint32_t>(1 + r);
      const simulation::SimulatedData data = test::simulateCase(c);
      const CalibrationEstimate e = runCalibrator(c, test::optionsFor(c), data);
      ours.add(e.valid ? extrinsicError(e.T_bc, c.T_bc) : ExtrinsicError{M_PI, 1e9});
      const HandEyePairs p = makePairs(c, data, pairs);
      for (std::size_t m = 0; m < kHandEyeMethods.size(); ++m) theirs[m].add(extrinsicError(handEye(p, kHandEyeMethods[m].id), c.T_bc));
    }
    std::printf("\ntau = %.0f ms, RMS over %d runs (ratio = method error / obscal error)\n", 1e3 * tau, runs);
    std::printf("%-12s %14s %14s %12s %12s\n", "method", "rot [mrad]", "trans [mm]", "ratio rot", "ratio trans");
    std::printf("%-12s %14.4f %14.4f %12s %12s\n", "obscal", 1e3 * ours.rotation(), 1e3 * ours.translation(), "1",
                "1");
    for (std::size_t m = 0; m < kHandEyeMethods.size(); ++m) {
      const double ratio_rot = theirs[m].rotation() / ours.rotation();
      const double ratio_trans = theirs[m].translation() / ours.translation();
      std::printf("%-12s %14.4f %14.4f %12.2f %12.2f\n", kHandEyeMethods[m].name, 1e3 * theirs[m].rotation(),
                  1e3 * theirs[m].translation(), ratio_rot, ratio_trans);
      if (o == 0) never_worse_at_0 = never_worse_at_0 && ratio_rot >= 1.0 && ratio_trans >= 1.0;
      if (o == 1) three_times_at_20 = three_times_at_20 && ratio_rot >= 3.0 && ratio_trans >= 3.0;
    }
  }
  std::printf("\n  aim never worse than any method at 0 ms: %s\n", never_worse_at_0 ? "met" : "MISSED");
  std::printf("  aim at least 3x better than every method at 20 ms: %s\n", three_times_at_20 ? "met" : "MISSED");
}

}  // namespace obscal::bench
