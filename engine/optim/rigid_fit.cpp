#include "optim/rigid_fit.h"

#include <cassert>
#include <cmath>

#include <Eigen/SVD>

namespace isoemp {
namespace {

constexpr int kRoll = 3, kPitch = 4, kYaw = 5;

// Rotation about W's z by the angle that best turns the centred points a onto b (3 x n).
Eigen::Matrix3d best_yaw(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  // sum_t b_t . Rz(phi) a_t = C cos(phi) + S sin(phi), largest at phi = atan2(S, C).
  const double C =
      (a.row(0).array() * b.row(0).array() + a.row(1).array() * b.row(1).array()).sum();
  const double S =
      (a.row(0).array() * b.row(1).array() - a.row(1).array() * b.row(0).array()).sum();
  return Eigen::AngleAxisd(std::atan2(S, C), Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// The proper rotation R maximizing sum_t b_t . R a_t (Kabsch).
Eigen::Matrix3d best_rotation(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  const Eigen::Matrix3d H = a * b.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double d = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixV() * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * svd.matrixU().transpose();
}

}  // namespace

Eigen::Isometry3d rigid_fit(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                            const LocationParameters& start, const std::array<bool, 6>& locked,
                            const Eigen::VectorXd& weights) {
  assert(from.rows() == to.rows() && from.cols() == 3 && to.cols() == 3 && from.rows() > 0);
  assert(weights.size() == 0 || weights.size() == from.rows());
  const Eigen::VectorXd p = weights.size()
                                ? Eigen::VectorXd(weights / weights.sum())
                                : Eigen::VectorXd::Constant(from.rows(), 1.0 / from.rows());
  const Eigen::Vector3d from_mean = from.transpose() * p;
  const Eigen::Vector3d to_mean = to.transpose() * p;
  // Centred, and each point scaled by the square root of its weight: a b^T is the weighted
  // cross-covariance.
  const Eigen::VectorXd root = p.cwiseSqrt();
  const Eigen::Matrix3Xd a =
      ((from.rowwise() - from_mean.transpose()).array().colwise() * root.array()).transpose();
  const Eigen::Matrix3Xd b =
      ((to.rowwise() - to_mean.transpose()).array().colwise() * root.array()).transpose();

  const Eigen::Isometry3d T0 = location_to_transform(start);
  Eigen::Matrix3d R;
  if (locked[kRoll] && locked[kPitch] && locked[kYaw]) {
    R = T0.linear();
  } else if (locked[kRoll] && locked[kPitch]) {
    // R = Rz(yaw) R0 with R0 = Ry(pitch0) Rx(roll0), the locked part.
    LocationParameters tilt = LocationParameters::Zero();
    tilt[kRoll] = start[kRoll];
    tilt[kPitch] = start[kPitch];
    const Eigen::Matrix3d R0 = location_to_transform(tilt).linear();
    R = best_yaw(R0 * a, b) * R0;
  } else {
    R = best_rotation(a, b);
    if (locked[kRoll] || locked[kPitch] || locked[kYaw]) {
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.linear() = R;
      LocationParameters p = transform_to_location(T);
      for (int i = kRoll; i <= kYaw; ++i) {
        if (locked[i]) p[i] = start[i];
      }
      R = location_to_transform(p).linear();
    }
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  // Per coordinate the squared distances sum separately: a free coordinate's best is the
  // centroids' difference whatever the locked ones hold.
  const Eigen::Vector3d t = to_mean - R * from_mean;
  for (int i = 0; i < 3; ++i) T.translation()[i] = locked[i] ? start[i] : t[i];
  return T;
}

Eigen::Isometry3d rigid_fit_distances(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                                      const LocationParameters& start,
                                      const std::array<bool, 6>& locked, int iterations,
                                      double floor) {
  Eigen::Isometry3d T = rigid_fit(from, to, start, locked);
  Eigen::VectorXd weights(from.rows());
  for (int k = 0; k < iterations; ++k) {
    const Eigen::MatrixXd placed =
        (from * T.linear().transpose()).rowwise() + T.translation().transpose();
    weights = (to - placed).rowwise().norm().cwiseMax(floor).cwiseInverse();
    T = rigid_fit(from, to, start, locked, weights);
  }
  return T;
}

}  // namespace isoemp
