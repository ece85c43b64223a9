#include "policy/location_transform.h"

#include <gtest/gtest.h>

namespace isoemp {
namespace {

TEST(LocationTransform, RoundTripsAndFollowsTheUrdfRpyConvention) {
  LocationParameters theta;
  theta << 0.3, -0.2, 0.5, 0.4, -0.7, 2.0;
  const Eigen::Isometry3d T = location_to_transform(theta);
  EXPECT_LT((transform_to_location(T) - theta).norm(), 1e-12);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((T.linear() - expected).norm(), 1e-12);
  EXPECT_EQ(location_component("yaw"), 5);
  EXPECT_EQ(location_component("x"), 0);
  EXPECT_EQ(location_component("twist"), -1);
}

}  // namespace
}  // namespace isoemp
