// The analytic null directions of each motion class, each named by its kind and the vectors its
// physical meaning refers to (docs/derivations.md Table 1 and (D51)-(D61): configuration A, its images for B, with
// the test that verifies each vector and the corrections of the source derivation).
//
// Contract
//   For a window, its classification and the nominal extrinsic, globalPoseNullDirections returns one
//   NullDirection per analytic null vector of every class the window is in, in the columns of
//   buildGlobalPoseSystem (physical units, world origin at the window start):
//     one-axis rotation            (0, -k_a, 0, k_b, 0)                              D51
//     constant twist (omega, v_b)  (0, 0, -omega, -v_b, 1)                           D52 (corrects the source)
//                                  (k_a, p_a x k_a, -k_b, -p_b x k_b, 0), p_b = omega x v_b/|omega|^2
//                                                                                    D53 (not in the source)
//     constant rate, world velocity (0, -v_a, -omega, 0, 1)                          D54
//     constant rotation            (0, C_0 e_i, 0, -e_i, 0), i = 1..3                 D55
//     one-axis translation         (k, 0, -C_0^T k, 0, 0)                            D56
//     constant velocity            (0, -v_a, 0, 0, 1)                                D57
//     rotation without translation (-k_a, 0, k_b, 0, 0)                              D58
//     constant rate, no translation (-C_0 omega, 0, 0, 0, 1)                         D59
//     no motion                    (0, 0, 0, 0, 1), (C_0 e_i, 0, -e_i, 0, 0)          D60
//   (time components for tau_bc; the source's tau_cb has the opposite sign, D2). globalPositionNullDirections
//   maps each to the columns of buildGlobalPositionSystem: (dphi_b, dr_b, dr_c + dphi_c x r_cb_b, dtau) (D61).
//   A direction is exact when the class's constraint holds exactly and approximate when it holds only
//   within the motion tolerances; matchNullDirections tells which lie in a computed nullspace.
//   The engine writes no prose: the sentences users read (the meaning and the motion that removes a
//   direction) are the output layer's, made from kind, axis and other (tools/output/null_direction_text.h).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/motion_sample.h"
#include "obscal/observability/observability_analysis.h"

namespace obscal {

// Which analytic null vector a direction is, and what `axis` and `other` of NullDirection hold for it
// (body: body frame, world: world frame; unset vectors are zero).
enum class NullDirectionKind {
  // Configurations A and B (globalPoseNullDirections, globalPositionNullDirections).
  kPositionAlongRotationAxis,           // D51: position and lever arm along axis = k_b (body)
  kTimeOffsetAlongBodyTwist,            // D52: time against the twist, axis = omega, other = v_b (body)
  kRotationAboutScrewAxis,              // D53: axis = k_b, other = the point p_b the screw axis passes (body)
  kTimeOffsetAlongVelocityAndRotation,  // D54: axis = v_a (world), other = omega (body)
  kPositionAlongBodyAxis,               // D55: position and lever arm along the body axis axis = e_i
  kOrientationAboutLineOfTravel,        // D56: axis = the line of travel k (world)
  kTimeOffsetAlongVelocity,             // D57: axis = v_a (world)
  kOrientationAboutRotationAxis,        // D58: axis = k_b (body)
  kTimeOffsetAboutRotationAxis,         // D59: axis = k_b (body)
  kTimeOffsetWithoutMotion,             // D60: the time offset alone
  kOrientationAboutBodyAxis,            // D60: orientation and extrinsic rotation about axis = e_i (body)
  // Configuration C (vins_null_directions.h).
  kScenePosition,                       // D62
  kSceneYaw,                            // D63
  kScale,                               // D64
  kSceneAttitude,                       // D65: about the world axis axis = e_i
  kImuPositionAlongBodyAxis,            // D65: IMU position and lever arm along the body axis axis = e_i
  kImuPositionAlongRotationAxis,        // D66
  kVerticalTurn,                        // D67
  // Configurations D, E, F (imu_null_directions.h; they also use kImuPositionAlongBodyAxis and
  // kImuPositionAlongRotationAxis for the same motion of IMU and lever arm, D90, D92).
  kGravityTiltAgainstAccelBias,         // D90: gravity tilted about the world axis `axis`, the accelerometer bias absorbs it
  kAttitudeAgainstExtrinsicRotation,    // D91: IMU attitude against the extrinsic rotation about the body axis `axis`
  kTimeOffsetAtConstantInput,           // D91: the time offset at a constant IMU input
  kGravityTiltAboutRotationAxis,        // D92: gravity tilted about the horizontal rotation axis `axis` (world)
  kLeverArmAtConstantRate,              // D93: IMU position and lever arm along the body axis `axis` at a constant rate
  kTurnAboutRotationAxis,               // D94: IMU, extrinsic and gravity turn about the rotation axis `axis` (body)
  kHeadingDriftAboutSpecificForce,      // D95: a gyro bias along the specific force `axis` (body), E only
  kOdometryWorldYaw,                    // D96: yaw of the world about gravity `axis` (world), F only
  kOdometryWorldPosition,               // D96: position of the world along `axis`, F only
};

// Every kind, in enum order.
const std::vector<NullDirectionKind>& allNullDirectionKinds();

struct NullDirection {
  MotionClass cause = MotionClass::kGeneral;
  NullDirectionKind kind = NullDirectionKind::kTimeOffsetWithoutMotion;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();   // see NullDirectionKind
  Eigen::Vector3d other = Eigen::Vector3d::Zero();  // see NullDirectionKind
  Eigen::VectorXd vector;  // in the system's columns, physical units
  bool in_nullspace = false;  // set by matchNullDirections
};

std::vector<NullDirection> globalPoseNullDirections(const std::vector<MotionSample>& window,
                                                    const MotionClassification& classification);
std::vector<NullDirection> globalPositionNullDirections(const std::vector<MotionSample>& window,
                                                        const MotionClassification& classification,
                                                        const Eigen::Vector3d& r_cb_b);

// Marks each direction that lies in the analysis' structural nullspace (distance below 1e-6 in
// unit-scaled coordinates) and returns the nullity those marked directions do not explain.
int matchNullDirections(const ObservabilityAnalysis& analysis, std::vector<NullDirection>* directions);

// True when `direction` moves calibration block `columns` (offset, size) by more than rounding.
bool touchesColumns(const NullDirection& direction, int offset, int size, const Eigen::VectorXd& column_scale);

}  // namespace obscal
