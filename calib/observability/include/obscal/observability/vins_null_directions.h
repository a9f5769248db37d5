// Analytic null directions of configuration C (vins_system.h columns, physical units), each with its
// NullDirectionKind (null_directions.h; the body or world axis e_i in `axis` where the kind names one,
// the sentences users read are the output layer's). Established and verified in test/observability/
// vins_test.cpp; docs/observability.md "VINS" and docs/derivations.md (D62)-(D67) give the derivations.
//
//   always      position: dr = e_i, dl_j = e_i                                  (D62)
//               yaw about gravity: dphi = g/|g|, dl_j = (g/|g|) x l_j          (D63; dv = dr = 0
//                                                                               under the left perturbation)
//   constant body acceleration a_b (D64: the source's scale vector extended with the lever arm):
//               scale: dv = v_0, dr = r_0, db_accel = -a_b, dl_j = l_j, dr_c = r_cb_b
//   constant rotation C_0 (D65; unfinished in the source), for u = e_1, e_2, e_3:
//               attitude: dphi = u, db_accel = C_0^T g^x u, dl_j = u x l_j        (the source's tentative
//                                                                               vector, which is right)
//               lever arm: dr = -C_0 u, dr_c = u
//   one-axis rotation about k_b (k_a = C_0 k_b): lever arm along the axis: dr = -k_a, dr_c = k_b  (D66)
//   one-axis rotation about gravity with constant body acceleration (D67, not in the source): the body
//               turns about the axis against the camera: dphi = -k_a, dv = k_a x v_0, dr = k_a x r_0,
//               db_accel = -k_b x f_0 (f = u_acc - b_accel, constant), dphi_c = k_b
// a_b = u_acc,0 - b_accel,0 + C_0^T g is the body-frame kinematic acceleration of the first interval.
#pragma once

#include <cstddef>
#include <vector>

#include "obscal/core/se3.h"
#include "obscal/observability/motion_classes.h"
#include "obscal/observability/null_directions.h"
#include "obscal/observability/vins_system.h"

namespace obscal {

std::vector<NullDirection> vinsNullDirections(const VinsScene& scene, const std::vector<std::size_t>& used_landmarks,
                                              const SE3& T_bc, const MotionClassification& classification);

}  // namespace obscal
