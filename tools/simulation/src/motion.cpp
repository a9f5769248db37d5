#include "obscal/simulation/motion.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "motion_model.h"
#include "obscal/core/errors.h"
#include "random.h"
#include "smooth_signal.h"

namespace obscal {
namespace simulation {
namespace {

using detail::RotationState;
using detail::SinusoidSum;
using detail::TranslationState;

// Stream tag of the generator that draws a motion's shape (sinusoid coefficients, directions).
constexpr std::uint32_t kMotionShapeTag = 0x6d6f7469;  // "moti"
// Below this |cos| between two unit axes they count as orthogonal for kPlanarTranslation.
constexpr double kOrthogonalTolerance = 1e-12;

void requirePositive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidArgument(std::string("MotionOptions.") + field + " must be finite and > 0, got " +
                          std::to_string(value));
  }
}

Eigen::Vector3d requireAxis(const Eigen::Vector3d& axis, const char* field) {
  if (!axis.allFinite() || axis.norm() < 1e-9) {
    throw InvalidArgument(std::string("MotionOptions.") + field + " must be a finite non-zero vector");
  }
  return axis.normalized();
}

Eigen::Vector3d randomUnitVector(std::mt19937& rng) {
  Eigen::Vector3d u;
  do {
    u = Eigen::Vector3d(detail::standardNormal(rng), detail::standardNormal(rng), detail::standardNormal(rng));
  } while (u.norm() < 1e-3);
  return u.normalized();
}

std::function<RotationState(double)> constantRotation(const SO3& C0) {
  return [C0](double) { return RotationState{C0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; };
}

std::function<RotationState(double)> fixedAxisRotation(const Eigen::Vector3d& k, SinusoidSum theta) {
  return [k, theta](double s) {
    const detail::ScalarDerivatives f = theta.at(s);
    return detail::axisRotation(k, f.value, f.rate, f.accel);
  };
}

// Z-Y-X Euler angles, each a smooth signal: rotation about axes that change with time.
std::function<RotationState(double)> generalRotation(SinusoidSum yaw, SinusoidSum pitch, SinusoidSum roll) {
  return [yaw, pitch, roll](double s) {
    const detail::ScalarDerivatives z = yaw.at(s), y = pitch.at(s), x = roll.at(s);
    const RotationState Rz = detail::axisRotation(Eigen::Vector3d::UnitZ(), z.value, z.rate, z.accel);
    const RotationState Ry = detail::axisRotation(Eigen::Vector3d::UnitY(), y.value, y.rate, y.accel);
    const RotationState Rx = detail::axisRotation(Eigen::Vector3d::UnitX(), x.value, x.rate, x.accel);
    return detail::composeRotations(detail::composeRotations(Rz, Ry), Rx);
  };
}

std::function<TranslationState(double)> noTranslation() {
  return [](double) { return TranslationState(); };
}

std::function<TranslationState(double)> threeAxisTranslation(std::mt19937& rng, double amplitude) {
  const SinusoidSum x = detail::randomSinusoids(rng, amplitude);
  const SinusoidSum y = detail::randomSinusoids(rng, amplitude);
  const SinusoidSum z = detail::randomSinusoids(rng, amplitude);
  return [x, y, z](double s) {
    const detail::ScalarDerivatives fx = x.at(s), fy = y.at(s), fz = z.at(s);
    return TranslationState{Eigen::Vector3d(fx.value, fy.value, fz.value), Eigen::Vector3d(fx.rate, fy.rate, fz.rate),
                            Eigen::Vector3d(fx.accel, fy.accel, fz.accel)};
  };
}

std::function<TranslationState(double)> lineTranslation(const Eigen::Vector3d& k, SinusoidSum f) {
  return [k, f](double s) {
    const detail::ScalarDerivatives d = f.at(s);
    return TranslationState{d.value * k, d.rate * k, d.accel * k};
  };
}

std::function<TranslationState(double)> planarTranslation(const Eigen::Vector3d& k, SinusoidSum x, SinusoidSum y) {
  const Eigen::Vector3d e1 = k.unitOrthogonal();
  const Eigen::Vector3d e2 = k.cross(e1);
  return [e1, e2, x, y](double s) {
    const detail::ScalarDerivatives fx = x.at(s), fy = y.at(s);
    return TranslationState{fx.value * e1 + fy.value * e2, fx.rate * e1 + fy.rate * e2, fx.accel * e1 + fy.accel * e2};
  };
}

std::function<TranslationState(double)> constantAccelerationTranslation(const Eigen::Vector3d& v0,
                                                                        const Eigen::Vector3d& a) {
  return [v0, a](double s) { return TranslationState{v0 * s + 0.5 * s * s * a, v0 + s * a, a}; };
}

// Position of a body moving with constant body velocity v_b while C = Exp(w s k), from r(0) = 0:
// with v_b = v_par k + v_perp, integrating Rodrigues' Exp(w s k) v_b gives
//   r = v_par s k + sin(w s)/w v_perp + (1 - cos(w s))/w (k x v_perp).
std::function<TranslationState(double)> helixTranslation(const Eigen::Vector3d& k, double w,
                                                         const Eigen::Vector3d& v_b) {
  const Eigen::Vector3d v_par = k.dot(v_b) * k;
  const Eigen::Vector3d v_perp = v_b - v_par;
  const Eigen::Vector3d k_x_v_perp = k.cross(v_perp);
  return [w, v_par, v_perp, k_x_v_perp](double s) {
    const double c = std::cos(w * s), sn = std::sin(w * s);
    return TranslationState{s * v_par + (sn / w) * v_perp + ((1.0 - c) / w) * k_x_v_perp,
                            v_par + c * v_perp + sn * k_x_v_perp, w * (-sn * v_perp + c * k_x_v_perp)};
  };
}

std::vector<Constraint> constraintsOf(MotionType type, const Eigen::Vector3d& k_rot, const Eigen::Vector3d& k_trans,
                                      const Eigen::Vector3d& v0, const Eigen::Vector3d& a0) {
  using C = Constraint;
  const bool orthogonal_axes = std::abs(k_rot.dot(k_trans)) < kOrthogonalTolerance;
  std::vector<Constraint> list;
  switch (type) {
    case MotionType::kGeneral:
      break;
    case MotionType::kOneAxisRotation:
      list = {C::kFixedRotationAxis};
      break;
    case MotionType::kConstantAngularAndLinearVelocity:
      list = {C::kFixedRotationAxis, C::kConstantAngularVelocity, C::kConstantBodyVelocity,
              C::kConstantBodyAcceleration};
      break;
    case MotionType::kConstantRotation:
      list = {C::kConstantRotation, C::kFixedRotationAxis, C::kConstantAngularVelocity};
      break;
    case MotionType::kOneAxisTranslationWithoutRotation:
      list = {C::kConstantRotation, C::kFixedRotationAxis, C::kConstantAngularVelocity, C::kOneAxisTranslation};
      if (orthogonal_axes) list.push_back(C::kPlanarTranslation);
      break;
    case MotionType::kConstantVelocityWithoutRotation:
      list = {C::kConstantRotation,      C::kFixedRotationAxis,        C::kConstantAngularVelocity,
              C::kConstantBodyVelocity,  C::kConstantWorldVelocity,    C::kOneAxisTranslation,
              C::kConstantBodyAcceleration, C::kConstantWorldAcceleration};
      if (orthogonal_axes) list.push_back(C::kPlanarTranslation);
      break;
    case MotionType::kOneAxisRotationWithoutTranslation:
      list = allConstraints();
      list.erase(std::remove_if(list.begin(), list.end(),
                                [](C c) { return c == C::kConstantRotation || c == C::kConstantAngularVelocity; }),
                 list.end());
      break;
    case MotionType::kConstantAngularVelocityWithoutTranslation:
      list = allConstraints();
      list.erase(std::remove(list.begin(), list.end(), C::kConstantRotation), list.end());
      break;
    case MotionType::kNoMotion:
      list = allConstraints();
      break;
    case MotionType::kConstantBodyAcceleration:
      list = {C::kConstantRotation, C::kFixedRotationAxis, C::kConstantAngularVelocity, C::kConstantBodyAcceleration,
              C::kConstantWorldAcceleration};
      // Only for a start velocity drawn parallel to a (or in the plane): measure zero, but exact.
      if (v0.cross(a0).norm() <= 1e-12 * v0.norm() * a0.norm()) list.push_back(C::kOneAxisTranslation);
      if (std::abs(k_rot.dot(v0)) < kOrthogonalTolerance * v0.norm() && orthogonal_axes) {
        list.push_back(C::kPlanarTranslation);
      }
      break;
    case MotionType::kPlanar:
      list = {C::kFixedRotationAxis, C::kPlanarTranslation};
      break;
  }
  std::sort(list.begin(), list.end());
  return list;
}

}  // namespace

Motion::Motion(MotionType type, const MotionOptions& options, std::shared_ptr<const detail::MotionModel> model)
    : type_(type),
      options_(options),
      rotation_axis_a_(options.rotation_axis_a.normalized()),
      translation_axis_a_(options.translation_axis_a.normalized()),
      model_(std::move(model)) {}

KinematicState Motion::stateAt(Timestamp t_ns, double shift_s) const {
  const double s = toSeconds(t_ns - options_.start_time_ns) + shift_s;
  const detail::RotationState rotation = model_->rotationAt(s);
  const detail::TranslationState translation = model_->translationAt(s);
  KinematicState state;
  state.T_ab = SE3(rotation.C_ab, translation.r_ba_a);
  state.omega_ba_b = rotation.omega_ba_b;
  state.alpha_ba_b = rotation.alpha_ba_b;
  state.v_ba_a = translation.v_ba_a;
  state.a_ba_a = translation.a_ba_a;
  return state;
}

bool Motion::satisfies(Constraint constraint) const {
  return std::find(constraints_.begin(), constraints_.end(), constraint) != constraints_.end();
}

Motion makeMotion(MotionType type, const MotionOptions& options) {
  requirePositive(options.duration_s, "duration_s");
  requirePositive(options.angle_amplitude_rad, "angle_amplitude_rad");
  requirePositive(options.angular_rate_rad_s, "angular_rate_rad_s");
  requirePositive(options.translation_amplitude_m, "translation_amplitude_m");
  requirePositive(options.speed_m_s, "speed_m_s");
  requirePositive(options.acceleration_m_s2, "acceleration_m_s2");
  const Eigen::Vector3d k_rot = requireAxis(options.rotation_axis_a, "rotation_axis_a");
  const Eigen::Vector3d k_trans = requireAxis(options.translation_axis_a, "translation_axis_a");

  std::mt19937 rng = detail::makeGenerator(options.seed, kMotionShapeTag);
  const double angle = options.angle_amplitude_rad;
  const double rate = options.angular_rate_rad_s;
  const SO3 C0 = SO3::Exp(angle * k_rot);
  // A yaw-like angle: mean rate plus oscillation, so the rate varies but the body keeps turning.
  const auto varying_angle = [&] { return detail::randomSinusoids(rng, angle, 0.0, rate); };

  std::function<RotationState(double)> rotation;
  std::function<TranslationState(double)> translation;
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d a0 = Eigen::Vector3d::Zero();
  switch (type) {
    case MotionType::kGeneral: {
      const SinusoidSum yaw = varying_angle();
      const SinusoidSum pitch = detail::randomSinusoids(rng, angle);
      const SinusoidSum roll = detail::randomSinusoids(rng, angle);
      rotation = generalRotation(yaw, pitch, roll);
      translation = threeAxisTranslation(rng, options.translation_amplitude_m);
      break;
    }
    case MotionType::kOneAxisRotation:
      rotation = fixedAxisRotation(k_rot, varying_angle());
      translation = threeAxisTranslation(rng, options.translation_amplitude_m);
      break;
    case MotionType::kConstantAngularAndLinearVelocity: {
      constexpr double kTilt = 0.5235987755982988;  // 30 deg out of the plane normal to k_rot
      const Eigen::Vector3d v_b = options.speed_m_s * (std::cos(kTilt) * k_rot.unitOrthogonal() + std::sin(kTilt) * k_rot);
      rotation = fixedAxisRotation(k_rot, SinusoidSum(0.0, rate, {}));
      translation = helixTranslation(k_rot, rate, v_b);
      break;
    }
    case MotionType::kConstantRotation:
      rotation = constantRotation(C0);
      translation = threeAxisTranslation(rng, options.translation_amplitude_m);
      break;
    case MotionType::kOneAxisTranslationWithoutRotation:
      rotation = constantRotation(C0);
      translation = lineTranslation(k_trans, detail::randomSinusoids(rng, options.translation_amplitude_m, 0.0,
                                                                     options.speed_m_s));
      break;
    case MotionType::kConstantVelocityWithoutRotation:
      rotation = constantRotation(C0);
      translation = lineTranslation(k_trans, SinusoidSum(0.0, options.speed_m_s, {}));
      break;
    case MotionType::kOneAxisRotationWithoutTranslation:
      rotation = fixedAxisRotation(k_rot, varying_angle());
      translation = noTranslation();
      break;
    case MotionType::kConstantAngularVelocityWithoutTranslation:
      rotation = fixedAxisRotation(k_rot, SinusoidSum(0.0, rate, {}));
      translation = noTranslation();
      break;
    case MotionType::kNoMotion:
      rotation = constantRotation(C0);
      translation = noTranslation();
      break;
    case MotionType::kConstantBodyAcceleration:
      v0 = options.speed_m_s * randomUnitVector(rng);
      a0 = options.acceleration_m_s2 * k_trans;
      rotation = constantRotation(C0);
      translation = constantAccelerationTranslation(v0, a0);
      break;
    case MotionType::kPlanar: {
      rotation = fixedAxisRotation(k_rot, varying_angle());
      const SinusoidSum x = detail::randomSinusoids(rng, options.translation_amplitude_m);
      const SinusoidSum y = detail::randomSinusoids(rng, options.translation_amplitude_m);
      translation = planarTranslation(k_rot, x, y);
      break;
    }
    default:
      throw InvalidArgument("makeMotion: unknown MotionType value " + std::to_string(static_cast<int>(type)));
  }
  Motion motion(type, options,
                std::make_shared<const detail::MotionModel>(std::move(rotation), std::move(translation)));
  motion.constraints_ = constraintsOf(type, k_rot, k_trans, v0, a0);
  return motion;
}

}  // namespace simulation
}  // namespace obscal
