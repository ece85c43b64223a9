find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests: shipped asset paths and the KDL oracle.
add_library(isoemp_test_support STATIC support/kdl_oracle.cpp)
target_include_directories(isoemp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isoemp_test_support PUBLIC libisoemp kdl_parser_peer GTest::gtest)
target_compile_definitions(isoemp_test_support PUBLIC ISOEMP_ASSETS_DIR="${ISOEMP_ASSETS_DIR}")

function(isoemp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE isoemp_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

isoemp_test(kinematics_test
  engine/kinematics/robot_model_test.cpp
  engine/kinematics/forward_kinematics_test.cpp
  engine/kinematics/geometric_jacobian_test.cpp)
isoemp_test(ik_test
  engine/ik/levenberg_marquardt_ik_test.cpp
  engine/ik/paper_algorithm1_ik_test.cpp
  engine/ik/kdl_ik_test.cpp
  engine/ik/trajectory_ik_test.cpp)
# Counts heap allocations by interposing malloc: its own executable.
isoemp_test(allocation_test engine/kinematics/allocation_test.cpp)

isoemp_test(cli_test app/cli/cli_test.cpp)
target_compile_definitions(cli_test PRIVATE ISOEMP_CLI="$<TARGET_FILE:isoemp>")
target_link_libraries(cli_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_test isoemp)
