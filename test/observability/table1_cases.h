// The rows of Table 1 (docs/derivations.md, (D51)-(D60)) as synthesised trajectories, each with the analytic null
// vectors of EVERY constraint the trajectory satisfies (a real trajectory satisfies several).
//
// Null vectors are in the project's conventions for configuration A (pose_sensor_systems.h):
//   n = (dphi_b, dr_b, dphi_c, dr_c, dtau_bc), world origin at the window's first position.
// The source derivation writes its vectors for tau_cb = -tau_bc; the comments quote them as it gives
// them, and the vectors are converted by negating the time component (D2). Where the source's vector
// is wrong or incomplete the case says so and the corrected vector is used (docs/derivations.md
// section 9). k_b is a body axis, k_a = C0 k_b its world direction (the source's C_k k = k is the
// case C0 = I).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "analytic_motions.h"
#include "obscal/core/skew.h"
#include "obscal/observability/motion_classes.h"

namespace obscal::test {

using Vector13d = Eigen::Matrix<double, 13, 1>;

inline Vector13d nullA(const Eigen::Vector3d& phi_b, const Eigen::Vector3d& r_b, const Eigen::Vector3d& phi_c,
                       const Eigen::Vector3d& r_c, double tau) {
  Vector13d n;
  n << phi_b, r_b, phi_c, r_c, tau;
  return n;
}

// The configuration-B image of an A null vector: the lever arm r_cb_b moves by dr_c + dphi_c x r_cb_b
// (the SE(3) split perturbation rotates r_cb_b with C_bc), C_bc itself drops out.
inline Eigen::VectorXd toPositionConfiguration(const Vector13d& n, const Eigen::Vector3d& r_cb_b) {
  Eigen::VectorXd b(10);
  b << n.segment<6>(0), n.segment<3>(9) - skew(r_cb_b) * n.segment<3>(6), n(12);
  return b;
}

struct NullVector {
  Vector13d n;
  std::string constraint;  // which constraint of the trajectory gives it
};

struct Table1Case {
  Table1Case(std::string n, AnalyticMotion m, std::vector<NullVector> e)
      : name(std::move(n)), motion(std::move(m)), expected(std::move(e)) {}
  std::string name;
  AnalyticMotion motion;
  std::vector<NullVector> expected;  // spans the whole nullspace
  std::vector<MotionClass> classes;  // every class the trajectory is in (classifyMotion, enum order)
};

struct Table1Nominal {
  SO3 C0 = SO3::Exp(Eigen::Vector3d(0.2, -0.3, 0.4));
  Eigen::Vector3d k_b = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  Eigen::Vector3d r0 = Eigen::Vector3d(5.0, -3.0, 2.0);
  SE3 T_bc = SE3(SO3::Exp(Eigen::Vector3d(0.1, 0.2, -0.3)), Eigen::Vector3d(0.3, -0.2, 0.15));
  Eigen::Vector3d k_a() const { return C0.matrix() * k_b; }
};

inline std::vector<NullVector> constantRotationVectors(const SO3& C0) {
  std::vector<NullVector> out;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
    // D55; the source's form: (0, C, 0, -1, 0)
    out.push_back({nullA(Eigen::Vector3d::Zero(), C0.matrix() * e, Eigen::Vector3d::Zero(), -e, 0.0),
                   "constant rotation (D55)"});
  }
  return out;
}

inline NullVector oneAxisRotationVector(const Table1Nominal& nom) {
  // D51; the source's form for C0 = I: (0, -k, 0, k, 0)
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  return {nullA(z, -nom.k_a(), z, nom.k_b, 0.0), "one-axis rotation (D51)"};
}

inline std::vector<Table1Case> table1Cases(const Table1Nominal& nom) {
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  const Eigen::Vector3d omega_b = 0.4 * nom.k_b;
  const Eigen::Vector3d v_b(0.5, 0.2, -0.3);             // not parallel to omega_b
  const Eigen::Vector3d v_a = Eigen::Vector3d(0.6, -0.4, 0.25);
  std::vector<Table1Case> cases;

  cases.push_back({"General", {generalRotation(), wavyTranslation(nom.r0)}, {}});

  cases.push_back({"OneAxisRotation",
                   {oneAxisRotation(nom.C0, nom.k_b, 0.3, 0.4), wavyTranslation(nom.r0)},
                   {oneAxisRotationVector(nom)}});

  // Constant body twist (a helix): the source's vector (0, v, omega, 0, 1) needs a constant WORLD
  // velocity and fails here; the null vector is (0, 0, -omega_b, -v_b, 1).
  // A constant twist xi also commutes with the rotation about its screw axis (the line through
  // p_b = omega x v_b / |omega|^2 along k_b in b, through p = C0 p_b along k_a in a): turning the body
  // trajectory about that world line and the extrinsic back about the body line leaves every
  // T_ab(t) T_bc unchanged. The source does not list this direction (D53).
  const Eigen::Vector3d p_b = omega_b.cross(v_b) / omega_b.squaredNorm();
  const Eigen::Vector3d p_a = nom.C0.matrix() * p_b;
  cases.push_back({"ConstantAngularAndLinearVelocity",
                   constantTwist(SE3(nom.C0, nom.r0), omega_b, v_b),
                   {oneAxisRotationVector(nom),
                    {nullA(z, z, -omega_b, -v_b, 1.0), "constant body twist (D52)"},
                    {nullA(nom.k_a(), p_a.cross(nom.k_a()), -nom.k_b, -p_b.cross(nom.k_b), 0.0),
                     "rotation about the screw axis (D53)"}}});

  // The source's reading of the row: constant body rate with constant world velocity (D54).
  cases.push_back({"ConstantAngularVelocityAndWorldVelocity",
                   {constantRate(nom.C0, omega_b), constantVelocity(nom.r0, v_a)},
                   {oneAxisRotationVector(nom),
                    {nullA(z, -v_a, -omega_b, z, 1.0), "constant rate and world velocity (D54)"}}});

  cases.push_back({"ConstantRotation", {fixedRotation(nom.C0), wavyTranslation(nom.r0)},
                   constantRotationVectors(nom.C0)});

  {
    const Eigen::Vector3d k = Eigen::Vector3d(0.6, 0.64, -0.48).normalized();
    Table1Case c{"OneAxisTranslationWithoutRotation", {fixedRotation(nom.C0), lineTranslation(nom.r0, k, 0.7)},
                 constantRotationVectors(nom.C0)};
    // D56: (k, 0, -C^T k, 0, 0)
    c.expected.push_back({nullA(k, z, -(nom.C0.matrix().transpose() * k), z, 0.0), "one-axis translation (D56)"});
    cases.push_back(c);
  }

  {
    Table1Case c{"ConstantVelocityWithoutRotation", {fixedRotation(nom.C0), constantVelocity(nom.r0, v_a)},
                 constantRotationVectors(nom.C0)};
    const Eigen::Vector3d k = v_a.normalized();
    c.expected.push_back({nullA(k, z, -(nom.C0.matrix().transpose() * k), z, 0.0), "one-axis translation (D56)"});
    // D57; the source's form: (0, v, 0, 0, 1) for tau_cb
    c.expected.push_back({nullA(z, -v_a, z, z, 1.0), "constant velocity (D57)"});
    cases.push_back(c);
  }

  {
    Table1Case c{"OneAxisRotationWithoutTranslation",
                 {oneAxisRotation(nom.C0, nom.k_b, 0.3, 0.4), noTranslation(nom.r0)},
                 {oneAxisRotationVector(nom)}};
    // D58: (-k, 0, C^T k, 0, 0)
    c.expected.push_back({nullA(-nom.k_a(), z, nom.k_b, z, 0.0), "rotation about the axis (D58)"});
    cases.push_back(c);
  }

  {
    Table1Case c{"ConstantAngularVelocityWithoutTranslation", {constantRate(nom.C0, omega_b), noTranslation(nom.r0)},
                 {oneAxisRotationVector(nom)}};
    c.expected.push_back({nullA(-nom.k_a(), z, nom.k_b, z, 0.0), "rotation about the axis (D58)"});
    // D59; the source's form: (C omega, 0, 0, 0, 1) for tau_cb
    c.expected.push_back(
        {nullA(-(nom.C0.matrix() * omega_b), z, z, z, 1.0), "constant angular velocity (D59)"});
    cases.push_back(c);
  }

  {
    Table1Case c{"NoMotion", {fixedRotation(nom.C0), noTranslation(nom.r0)}, constantRotationVectors(nom.C0)};
    c.expected.push_back({nullA(z, z, z, z, 1.0), "no motion: time offset (D60)"});
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
      // D60: (C, 0, -1, 0, 0)
      c.expected.push_back({nullA(nom.C0.matrix() * e, z, -e, z, 0.0), "no motion: rotation (D60)"});
    }
    cases.push_back(c);
  }
  using M = MotionClass;
  const std::vector<std::vector<MotionClass>> classes{
      {M::kGeneral},
      {M::kOneAxisRotation},
      {M::kOneAxisRotation, M::kConstantAngularAndLinearVelocity, M::kConstantBodyAcceleration},
      {M::kOneAxisRotation, M::kConstantAngularAndLinearVelocity, M::kConstantBodyAcceleration},
      {M::kConstantRotation},
      {M::kConstantRotation, M::kOneAxisTranslationWithoutRotation},
      {M::kConstantRotation, M::kOneAxisTranslationWithoutRotation, M::kConstantVelocityWithoutRotation,
       M::kConstantBodyAcceleration},
      {M::kOneAxisRotation, M::kOneAxisRotationWithoutTranslation, M::kConstantBodyAcceleration},
      {M::kOneAxisRotation, M::kConstantAngularAndLinearVelocity, M::kOneAxisRotationWithoutTranslation,
       M::kConstantAngularVelocityWithoutTranslation, M::kConstantBodyAcceleration},
      {M::kConstantRotation, M::kNoMotion, M::kConstantBodyAcceleration}};
  for (std::size_t i = 0; i < cases.size(); ++i) cases[i].classes = classes.at(i);
  return cases;
}

}  // namespace obscal::test
