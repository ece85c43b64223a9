#pragma once

namespace isoemp {

// One roll-out's cost C = C_IK + C_MP (paper eqs. 5-7), term by term, weights applied.
struct CostBreakdown {
  double total = 0.0;
  double ik = 0.0;             // w * sum_t ||e_t||
  double dissimilarity = 0.0;  // v1 * sum_t ||X_H,t - X_D,t||
  double collision = 0.0;      // v2 * sum_t max(0, margin - d_t)
  double via_point = 0.0;      // v3 * sum over via-points of position/orientation/speed misses
  double joint_acceleration = 0.0;
  double limits = 0.0;  // v4 * sum_t sum_j over-limit fractions of |qd| and |qdd|
};

}  // namespace isoemp
