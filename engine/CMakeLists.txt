add_library(libisoemp
  kinematics/robot_model.cpp
  kinematics/forward_kinematics.cpp
  kinematics/geometric_jacobian.cpp
  ik/ik_result_fill.cpp
  ik/ik_solver.cpp
  ik/levenberg_marquardt_ik.cpp
  ik/paper_algorithm1_ik.cpp
  ik/kdl_ik.cpp
  ik/trajectory_ik.cpp
  policy/gaussian_basis.cpp
  policy/location_transform.cpp
  optim/exploration_noise.cpp
  optim/policy_updater.cpp
  collision/collision_world.cpp
  cost/cost_model.cpp
  demonstration/csv_demonstration_reader.cpp
  optim/rollout.cpp
  optim/worker_pool.cpp
  optim/isoemp_optimizer.cpp
  scene/scene.cpp
  scene/problem_builder.cpp
  report/atomic_file.cpp
  report/result_writer.cpp
)
target_include_directories(libisoemp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES} PkgConfig::BULLET
          nlohmann_json::nlohmann_json)
target_include_directories(libisoemp PRIVATE ${orocos_kdl_INCLUDE_DIRS})
set_target_properties(libisoemp PROPERTIES OUTPUT_NAME isoemp)
