#include "nearest_rotation.h"

#include <Eigen/SVD>

namespace obscal::detail {

SO3 nearestRotation(const Eigen::Matrix3d& M) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Vector3d d(1.0, 1.0, (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  return SO3::fromMatrix(svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose());
}

}  // namespace obscal::detail
