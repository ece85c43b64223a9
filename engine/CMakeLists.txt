find_package(assimp REQUIRED)
# The URDF's own XML, for what urdfdom does not keep (whether a material has a colour).
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)

add_library(libisoemp
  common/text_file.cpp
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
  optim/search_distribution.cpp
  geometry/triangle_mesh.cpp
  geometry/mesh_file.cpp
  collision/closed_form_distance.cpp
  collision/collision_world.cpp
  dynamics/joint_rates.cpp
  dynamics/joint_limits.cpp
  dynamics/inverse_dynamics.cpp
  dynamics/limits_verdict.cpp
  dynamics/cubic_hermite.cpp
  dynamics/dynamics_replay.cpp
  timing/joint_path_spline.cpp
  timing/path_constraints.cpp
  timing/reachability.cpp
  timing/time_parameterization.cpp
  timing/moving_average.cpp
  timing/retiming.cpp
  cost/cost_model.cpp
  cost/via_point_outcome.cpp
  demonstration/csv_demonstration_reader.cpp
  demonstration/text_table.cpp
  demonstration/marker_selection.cpp
  demonstration/trc_reader.cpp
  demonstration/c3d_reader.cpp
  demonstration/bvh_reader.cpp
  demonstration/demonstration_preparation.cpp
  demonstration/demonstration_loader.cpp
  optim/rollout.cpp
  optim/worker_pool.cpp
  optim/isoemp_optimizer.cpp
  optim/stomp_optimizer.cpp
  optim/rigid_fit.cpp
  optim/via_point_projection.cpp
  scene/scene.cpp
  scene/problem_builder.cpp
  report/atomic_file.cpp
  report/delivered_trajectory.cpp
  report/joint_path_csv.cpp
  report/result_writer.cpp
  report/result_reader.cpp
  report/dynamics_check.cpp
  report/output_folder.cpp
  report/joint_trajectory.cpp
  report/ros_joint_trajectory.cpp
  report/trajectory_export.cpp
)
# Files with functions cloned for AVX2 (common/cpu_dispatch.h): no fused multiply-adds, so
# that every copy rounds as the plain x86-64 one does.
set_property(SOURCE kinematics/forward_kinematics.cpp policy/gaussian_basis.cpp
                    dynamics/joint_rates.cpp
             APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(libisoemp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES} PkgConfig::BULLET assimp::assimp PkgConfig::TINYXML2
          nlohmann_json::nlohmann_json)
target_include_directories(libisoemp PRIVATE ${orocos_kdl_INCLUDE_DIRS})
set_target_properties(libisoemp PROPERTIES OUTPUT_NAME isoemp)

# --- libisoemp_render: the OpenGL 3.3 core renderer (editor and headless) ---------------
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# glad2 loader generated at build time (python3-glad).
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --out-path ${GLAD_DIR} c
  COMMENT "Generating the glad OpenGL 3.3 core loader")
add_library(isoemp_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(isoemp_glad PUBLIC ${GLAD_DIR}/include)
set_target_properties(isoemp_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB ISOEMP_SHADERS ${CMAKE_SOURCE_DIR}/shaders/*)
set(SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_SOURCE_DIR}/shaders -DOUTPUT=${SHADER_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${ISOEMP_SHADERS} ${CMAKE_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders")

add_library(libisoemp_render
  ${SHADER_CPP}
  render/png_image.cpp
  render/orbit_camera.cpp
  render/driver_heap.cpp
  render/osmesa_context.cpp
  render/glfw_window_context.cpp
  render/renderer.cpp
  render/render_frame.cpp
  render/headless_picture.cpp
)
target_include_directories(libisoemp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp_render
  PUBLIC libisoemp
  PRIVATE isoemp_glad PkgConfig::OSMESA PkgConfig::GLFW PkgConfig::STB
          ${CMAKE_DL_LIBS})
set_target_properties(libisoemp_render PROPERTIES OUTPUT_NAME isoemp_render)

# --- libisoemp_batch: batch manifests, jobs, resume, shards, the batch summary ------------
add_library(libisoemp_batch
  batch/scene_run.cpp
  batch/file_hash.cpp
  batch/batch_manifest.cpp
  batch/job_record.cpp
  batch/batch_summary.cpp
  batch/batch_runner.cpp
)
target_include_directories(libisoemp_batch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp_batch
  PUBLIC libisoemp libisoemp_render PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(libisoemp_batch PROPERTIES OUTPUT_NAME isoemp_batch)

# The readers of outside bytes, which the fuzz targets in tests/fuzz drive (cmake/sanitizers.cmake).
if(ISOEMP_FUZZ_COVERAGE)
  file(GLOB ISOEMP_READER_SOURCES demonstration/*.cpp scene/*.cpp geometry/*.cpp)
  list(APPEND ISOEMP_READER_SOURCES kinematics/robot_model.cpp batch/batch_manifest.cpp)
  set_property(SOURCE ${ISOEMP_READER_SOURCES} APPEND PROPERTY COMPILE_OPTIONS ${ISOEMP_FUZZ_COVERAGE})
endif()

# --- libisoemp_experiment: the paper's experiments (tables, gnuplot figures, snapshots) ---
add_library(libisoemp_experiment
  experiment/experiment.cpp
  experiment/experiment_context.cpp
  experiment/gnuplot.cpp
  experiment/letter_a_experiment.cpp
  experiment/golf_scale_experiment.cpp
  experiment/robots_experiment.cpp
  experiment/speeds_experiment.cpp
  experiment/updaters_experiment.cpp
  experiment/scaling_study.cpp
)
target_include_directories(libisoemp_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp_experiment
  PUBLIC libisoemp libisoemp_render PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(libisoemp_experiment PROPERTIES OUTPUT_NAME isoemp_experiment)
