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
)
target_include_directories(libisoemp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_include_directories(libisoemp PRIVATE ${orocos_kdl_INCLUDE_DIRS})
set_target_properties(libisoemp PROPERTIES OUTPUT_NAME isoemp)
