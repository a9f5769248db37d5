#include "obscal/simulation/target_motion.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "motion_model.h"
#include "obscal/core/errors.h"
#include "obscal/simulation/target_renderer.h"
#include "random.h"
#include "smooth_signal.h"

namespace obscal {
namespace simulation {
namespace {

using detail::RotationState;
using detail::ScalarDerivatives;
using detail::SinusoidSum;
using detail::TranslationState;

constexpr std::uint32_t kTargetMotionTag = 0x77617665;  // "wave"
constexpr double kTwoPi = 6.283185307179586476925286766559;

void require(bool ok, const char* field, const char* what, double value) {
  if (!ok) {
    throw InvalidArgument(std::string("TargetMotionOptions.") + field + " must be " + what + ", got " +
                          std::to_string(value));
  }
}

// Two sinusoids of total amplitude <= amplitude, frequencies uniform in [f_min, f_max] Hz.
SinusoidSum waveSinusoids(std::mt19937& rng, double amplitude, double offset, double f_min, double f_max) {
  std::vector<SinusoidSum::Term> terms;
  for (int i = 0; i < 2; ++i) {
    const double a = 0.5 * amplitude * detail::uniform(rng, 0.6, 1.0);
    const double w = kTwoPi * detail::uniform(rng, f_min, f_max);
    const double p = kTwoPi * detail::uniform01(rng);
    terms.push_back({a, w, p});
  }
  return SinusoidSum(offset, 0.0, std::move(terms));
}

// The camera's curve C_tc(s), r_ct_t(s) of the header, with derivatives in the Motion's terms.
struct CameraCurve {
  SO3 C_look;
  Eigen::Vector3d p0;
  SinusoidSum roll, yaw, pitch, distance, wander_x, wander_y, wander_z;
  bool one_axis;

  RotationState rotation(double s) const {
    const RotationState look{C_look, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    const ScalarDerivatives z = roll.at(s);
    RotationState C = detail::composeRotations(look, detail::axisRotation(Eigen::Vector3d::UnitZ(), z.value, z.rate,
                                                                          z.accel));
    if (one_axis) return C;
    const ScalarDerivatives y = yaw.at(s), x = pitch.at(s);
    C = detail::composeRotations(C, detail::axisRotation(Eigen::Vector3d::UnitY(), y.value, y.rate, y.accel));
    return detail::composeRotations(C, detail::axisRotation(Eigen::Vector3d::UnitX(), x.value, x.rate, x.accel));
  }

  // u = C e3 (optical axis in t), u' = C (omega x e3), u'' = C (alpha x e3 + omega x (omega x e3)).
  TranslationState translation(double s, const RotationState& C) const {
    const Eigen::Matrix3d R = C.C_ab.matrix();
    const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d w_x_e3 = C.omega_ba_b.cross(e3);
    const Eigen::Vector3d u = R * e3;
    const Eigen::Vector3d du = R * w_x_e3;
    const Eigen::Vector3d ddu = R * (C.alpha_ba_b.cross(e3) + C.omega_ba_b.cross(w_x_e3));
    const ScalarDerivatives d = distance.at(s), wx = wander_x.at(s), wy = wander_y.at(s), wz = wander_z.at(s);
    TranslationState x;
    x.r_ba_a = p0 - d.value * u + Eigen::Vector3d(wx.value, wy.value, wz.value);
    x.v_ba_a = -d.rate * u - d.value * du + Eigen::Vector3d(wx.rate, wy.rate, wz.rate);
    x.a_ba_a = -d.accel * u - 2.0 * d.rate * du - d.value * ddu + Eigen::Vector3d(wx.accel, wy.accel, wz.accel);
    return x;
  }
};

}  // namespace

Eigen::Vector3d targetCentre(const CalibrationTarget& target) {
  Eigen::Vector3d low = target.corners().front(), high = low;
  for (const Eigen::Vector3d& p : target.corners()) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  return 0.5 * (low + high);
}

Motion makeTargetMotion(const TargetMotionOptions& o, const SE3& T_bc) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  require(positive(o.duration_s), "duration_s", "finite and > 0", o.duration_s);
  require(positive(o.distance_m), "distance_m", "finite and > 0", o.distance_m);
  require(non_negative(o.distance_amplitude_m) && o.distance_amplitude_m < o.distance_m, "distance_amplitude_m",
          "finite, >= 0 and < distance_m", o.distance_amplitude_m);
  require(positive(o.angle_amplitude_rad), "angle_amplitude_rad", "finite and > 0", o.angle_amplitude_rad);
  require(non_negative(o.wander_amplitude_m), "wander_amplitude_m", "finite and >= 0", o.wander_amplitude_m);
  require(positive(o.min_frequency_hz), "min_frequency_hz", "finite and > 0", o.min_frequency_hz);
  require(positive(o.max_frequency_hz) && o.max_frequency_hz >= o.min_frequency_hz, "max_frequency_hz",
          "finite and >= min_frequency_hz", o.max_frequency_hz);
  if (!o.target_centre_t.allFinite()) throw InvalidArgument("TargetMotionOptions.target_centre_t must be finite");

  std::mt19937 rng = detail::makeGenerator(o.seed, kTargetMotionTag);
  const auto angle = [&] { return waveSinusoids(rng, o.angle_amplitude_rad, 0.0, o.min_frequency_hz, o.max_frequency_hz); };
  const auto length = [&](double amplitude, double offset) {
    return waveSinusoids(rng, amplitude, offset, o.min_frequency_hz, o.max_frequency_hz);
  };
  const Eigen::Vector3d p0 = o.target_centre_t;
  // Every curve is drawn whether used or not, so one_axis changes nothing but the rotation.
  const SinusoidSum roll = angle(), yaw = angle(), pitch = angle();
  const SinusoidSum distance = length(o.distance_amplitude_m, o.distance_m);
  const SinusoidSum wx = length(o.wander_amplitude_m, 0.0), wy = length(o.wander_amplitude_m, 0.0),
                    wz = length(o.wander_amplitude_m, 0.0);
  const CameraCurve camera{cameraLookingAt(p0 + o.distance_m * Eigen::Vector3d::UnitZ(), p0).rotation(),
                           p0, roll, yaw, pitch, distance, wx, wy, wz, o.one_axis};

  const SE3 T_cb = T_bc.inverse();
  const RotationState C_cb{T_cb.rotation(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  const Eigen::Vector3d r_bc_c = T_cb.translation();
  auto rotation = [camera, C_cb](double s) { return detail::composeRotations(camera.rotation(s), C_cb); };
  auto translation = [camera, r_bc_c](double s) {
    const RotationState C = camera.rotation(s);
    TranslationState x = camera.translation(s, C);
    const Eigen::Matrix3d R = C.C_ab.matrix();
    const Eigen::Vector3d w_x_r = C.omega_ba_b.cross(r_bc_c);
    x.r_ba_a += R * r_bc_c;
    x.v_ba_a += R * w_x_r;
    x.a_ba_a += R * (C.alpha_ba_b.cross(r_bc_c) + C.omega_ba_b.cross(w_x_r));
    return x;
  };

  MotionOptions options;
  options.duration_s = o.duration_s;
  options.start_time_ns = o.start_time_ns;
  options.seed = o.seed;
  options.rotation_axis_a = -Eigen::Vector3d::UnitZ();
  Motion motion(MotionType::kGeneral, options,
                std::make_shared<const detail::MotionModel>(std::move(rotation), std::move(translation)));
  return motion;
}

}  // namespace simulation
}  // namespace obscal
