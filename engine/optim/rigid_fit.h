#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "policy/location_transform.h"

namespace isoemp {

// The rigid placement T_WD that brings the points `from` (T x 3, in D) closest to `to`
// (T x 3, in W): argmin sum_t ||to_t - T from_t||^2 over the location components that are not
// `locked`, the locked ones kept at their values in `start` (theta_L's order: x, y, z, roll,
// pitch, yaw; T_WD = Trans * Rz(yaw) * Ry(pitch) * Rx(roll)). Exact when the rotation is all
// free (Kabsch 1976: the SVD of the cross-covariance, its sign chosen so that T never
// mirrors), all locked, or free only in yaw with roll and pitch locked (the planar letter's
// case: a closed-form angle about W's z; a full Kabsch would mirror a planar D when that fits
// better). Other rotation locks take the full fit with their locked angles put back, then
// the best translation for that rotation: close, not exact. A translation component that is
// locked keeps its value; the others are the centroids' difference after the rotation.
// `weights` (T, >= 0, empty: all 1) weigh each point's squared distance.
Eigen::Isometry3d rigid_fit(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                            const LocationParameters& start = LocationParameters::Zero(),
                            const std::array<bool, 6>& locked = {},
                            const Eigen::VectorXd& weights = Eigen::VectorXd());

// The same freedom, fitted to the sum of the distances sum_t ||to_t - T from_t|| (what the
// dissimilarity and the IK term charge) instead of their squares: iteratively reweighted
// least squares (Weiszfeld), each point weighted 1 / max(its distance, `floor`), from the
// least-squares fit. Where part of `to` has left the shape (a path that cannot reach part of
// the letter), the squares drag the whole fit towards that part; the distances keep the rest
// in place.
Eigen::Isometry3d rigid_fit_distances(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to,
                                      const LocationParameters& start = LocationParameters::Zero(),
                                      const std::array<bool, 6>& locked = {}, int iterations = 20,
                                      double floor = 1e-6);

}  // namespace isoemp
