cmake_minimum_required(VERSION 3.18)
project(isoemp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

option(ISOEMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ISOEMP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
set(ISOEMP_SANITIZE "" CACHE STRING "Sanitizers for the whole build: address,undefined or thread")
include(cmake/sanitizers.cmake)

# Dependencies: Debian 12 packages only (scripts/setup.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Debian's BulletConfig.cmake is broken; pkg-config's double-precision build works.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# kdl_parser's CMake config wants ROS's ament, its .pc wants rosconsole: find it by hand.
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp REQUIRED)
add_library(kdl_parser_peer INTERFACE)
target_link_libraries(kdl_parser_peer INTERFACE ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES})
target_include_directories(kdl_parser_peer INTERFACE ${KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})

set(ISOEMP_ASSETS_DIR "${CMAKE_SOURCE_DIR}/assets")

add_subdirectory(engine)
add_subdirectory(app)
add_subdirectory(docs)
include(cmake/install.cmake)

if(ISOEMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ISOEMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
