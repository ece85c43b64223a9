// "Place near the robot": frame D moves so that the demonstration's bounding box is centred
// in the robot's reachable workspace, sampled by FK.
#include "placement.h"

#include <gtest/gtest.h>

#include "editor_document.h"
#include "policy/location_transform.h"
#include "scene/problem_builder.h"
#include "support/test_paths.h"

namespace isoemp::editor {
namespace {

TEST(Placement, CentresTheDemonstrationInTheReachableWorkspace) {
  EditorDocument doc;
  doc.open(test::asset("scenes/golf_lwr4.json"));
  Scene far = doc.scene();
  far.location.xyz += Eigen::Vector3d(2.5, -1.5, 1.0);  // a lab capture metres away
  doc.edit(far, "move D far");
  const auto problem = build_problem(doc.scene());

  const Eigen::AlignedBox3d reach = reachable_workspace(*problem->model);
  // The LWR 4+ reaches about 1.1 m around its shoulder.
  EXPECT_GT(reach.sizes().x(), 1.5);
  EXPECT_LT(reach.sizes().x(), 2.6);
  EXPECT_EQ(reach.center(), reachable_workspace(*problem->model).center());  // seeded

  const Scene placed = placed_near_robot(doc.scene(), *problem);
  EXPECT_EQ(placed.location.rpy, doc.scene().location.rpy);
  LocationParameters theta_L;
  theta_L << placed.location.xyz, placed.location.rpy;
  Eigen::AlignedBox3d demo;
  for (Eigen::Index t = 0; t < problem->X_H.rows(); ++t)
    demo.extend(location_to_transform(theta_L) * Eigen::Vector3d(problem->X_H.row(t).transpose()));
  EXPECT_LT((demo.center() - reach.center()).norm(), 1e-9);

  doc.edit(placed, "place near the robot");
  EXPECT_TRUE(doc.undo());  // one step back: D where it was
  EXPECT_EQ(doc.scene().location.xyz, far.location.xyz);
}

}  // namespace
}  // namespace isoemp::editor
