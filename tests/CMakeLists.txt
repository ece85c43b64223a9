find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for tests: shipped asset paths and the KDL oracle.
add_library(isoemp_test_support STATIC support/kdl_oracle.cpp support/test_paths.cpp
  support/robot_gallery.cpp)
target_include_directories(isoemp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(isoemp_test_support PUBLIC libisoemp kdl_parser_peer GTest::gtest)
target_compile_definitions(isoemp_test_support PUBLIC ISOEMP_ASSETS_DIR="${ISOEMP_ASSETS_DIR}")

# ${name}_PROPERTIES, where set, are given to each of its tests.
function(isoemp_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE isoemp_test_support GTest::gtest_main)
  if(DEFINED ${name}_PROPERTIES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${${name}_PROPERTIES})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

isoemp_test(common_test engine/common/random_stream_test.cpp engine/common/text_file_test.cpp)
isoemp_test(kinematics_test
  engine/kinematics/robot_model_test.cpp
  engine/kinematics/forward_kinematics_test.cpp
  engine/kinematics/geometric_jacobian_test.cpp
  engine/kinematics/robot_gallery_model_test.cpp
  engine/kinematics/fast_sincos_test.cpp
  engine/kinematics/robot_model_input_test.cpp)
target_compile_definitions(kinematics_test PRIVATE
  ISOEMP_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
# forward_kinematics once more, plain x86-64 only and under other names: the oracle for the
# AVX2 copy the library dispatches to (forward_kinematics_clone_test.cpp).
add_library(forward_kinematics_plain OBJECT ${PROJECT_SOURCE_DIR}/engine/kinematics/forward_kinematics.cpp)
target_link_libraries(forward_kinematics_plain PRIVATE libisoemp)
target_compile_definitions(forward_kinematics_plain PRIVATE ISOEMP_AVX2_CLONE=
  forward_kinematics=forward_kinematics_plain link_pose=link_pose_plain end_pose=end_pose_plain)
target_compile_options(forward_kinematics_plain PRIVATE -ffp-contract=off)
target_sources(kinematics_test PRIVATE engine/kinematics/forward_kinematics_clone_test.cpp
  $<TARGET_OBJECTS:forward_kinematics_plain>)
isoemp_test(ik_test
  engine/ik/levenberg_marquardt_ik_test.cpp
  engine/ik/paper_algorithm1_ik_test.cpp
  engine/ik/kdl_ik_test.cpp
  engine/ik/trajectory_ik_test.cpp)
isoemp_test(policy_test
  engine/policy/gaussian_basis_test.cpp
  engine/policy/location_transform_test.cpp)
isoemp_test(collision_test engine/collision/collision_world_test.cpp engine/collision/arm_collision_test.cpp engine/collision/closed_form_distance_test.cpp
  engine/collision/collada_collision_test.cpp)
isoemp_test(geometry_test engine/geometry/triangle_mesh_test.cpp
  engine/geometry/collada_mesh_test.cpp)
isoemp_test(timing_test
  engine/timing/joint_path_spline_test.cpp
  engine/timing/moving_average_test.cpp
  engine/timing/reachability_test.cpp
  engine/timing/retiming_test.cpp)
isoemp_test(cost_test engine/cost/cost_model_test.cpp engine/cost/via_point_outcome_test.cpp)
isoemp_test(dynamics_test
  engine/dynamics/joint_rates_test.cpp
  engine/dynamics/inverse_dynamics_test.cpp
  engine/dynamics/dynamics_replay_test.cpp)
isoemp_test(demonstration_test
  engine/demonstration/csv_demonstration_reader_test.cpp
  engine/demonstration/c3d_reader_test.cpp
  engine/demonstration/c3d_vendor_variants_test.cpp
  engine/demonstration/c3d_writer.cpp
  engine/demonstration/marker_selection_test.cpp
  engine/demonstration/bvh_reader_test.cpp
  engine/demonstration/trc_reader_test.cpp
  engine/demonstration/demonstration_preparation_test.cpp
  engine/demonstration/demonstration_loader_test.cpp)
# Under a sanitizer, repetitions over seeds that prove a statistical claim (and no more code)
# run fewer seeds: the ASan suite's longest test was ten letter searches twice over.
if(ISOEMP_SANITIZE)
  set(ISOEMP_TEST_SANITIZED ISOEMP_TEST_UNDER_SANITIZER=1)
endif()
isoemp_test(optim_test
  engine/optim/exploration_noise_test.cpp
  engine/optim/policy_updater_test.cpp
  engine/optim/search_distribution_test.cpp
  engine/optim/isoemp_optimizer_test.cpp
  engine/optim/stomp_optimizer_test.cpp
  engine/optim/rigid_fit_test.cpp
  engine/optim/worker_pool_test.cpp
  engine/optim/worker_pool_race_test.cpp
  engine/optim/via_point_projection_test.cpp)
target_compile_definitions(optim_test PRIVATE ${ISOEMP_TEST_SANITIZED})
isoemp_test(scene_test engine/scene/scene_test.cpp engine/scene/problem_inputs_test.cpp)
isoemp_test(report_test engine/report/atomic_file_test.cpp engine/report/joint_trajectory_test.cpp)
isoemp_test(batch_test engine/batch/batch_manifest_test.cpp engine/batch/batch_runner_test.cpp
  engine/batch/batch_summary_test.cpp)
target_link_libraries(batch_test PRIVATE libisoemp_batch)
isoemp_test(render_test
  engine/render/render_frame_test.cpp
  engine/render/renderer_golden_test.cpp
  engine/render/renderer_in_place_test.cpp
  engine/render/collada_render_test.cpp
  engine/render/driver_heap_test.cpp
  support/golden_image.cpp)
target_link_libraries(render_test PRIVATE libisoemp_render)
target_compile_definitions(render_test PRIVATE ${ISOEMP_TEST_SANITIZED})
target_compile_definitions(render_test PRIVATE ISOEMP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# A real window needs a display: ctest runs it inside a virtual X server.
add_executable(window_test engine/render/glfw_window_context_test.cpp)
target_link_libraries(window_test PRIVATE isoemp_test_support GTest::gtest_main libisoemp_render)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME GlfwWindowContext.UnderXvfb COMMAND ${XVFB_RUN} -a $<TARGET_FILE:window_test>)

# Counts heap allocations by interposing malloc: its own executable. Not with a sanitizer,
# whose runtime owns malloc.
if(NOT ISOEMP_SANITIZE)
  isoemp_test(allocation_test engine/kinematics/allocation_test.cpp)
endif()

# The editor's state, worker and view math, without a window.
isoemp_test(editor_test
  app/editor/undo_history_test.cpp
  app/editor/editor_document_test.cpp
  app/editor/optimization_session_test.cpp
  app/editor/view_math_test.cpp
  app/editor/user_files_test.cpp
  app/editor/capture_picker_test.cpp
  app/editor/typed_path_test.cpp
  app/editor/placement_test.cpp
  app/editor/via_point_phase_test.cpp)
target_link_libraries(editor_test PRIVATE libisoemp_editor_model)
# The editor driven frame by frame on OSMesa, with a scripted mouse and keyboard.
isoemp_test(editor_interaction_test app/editor/editor_interaction_test.cpp
  app/editor/dynamics_playback_test.cpp app/editor/editor_capture_test.cpp
  app/editor/editor_resize_save_test.cpp app/editor/editor_click_test.cpp
  app/editor/capture_files.cpp engine/demonstration/c3d_writer.cpp)
target_link_libraries(editor_interaction_test PRIVATE libisoemp_editor)
# The editor in a real window, under a virtual X server.
add_executable(editor_window_test app/editor/editor_window_test.cpp
  app/editor/capture_files.cpp engine/demonstration/c3d_writer.cpp)
target_link_libraries(editor_window_test PRIVATE isoemp_test_support GTest::gtest_main
                                                 libisoemp_editor)
add_test(NAME EditorWindow.UnderXvfb COMMAND ${XVFB_RUN} -a $<TARGET_FILE:editor_window_test>)
# An editor script in a real window (isoemp edit --script without --headless).
add_test(NAME EditScript.InAWindowUnderXvfb
  COMMAND ${XVFB_RUN} -a $<TARGET_FILE:isoemp> edit
          ${CMAKE_SOURCE_DIR}/assets/scenes/letter_a_planar3r.json --threads 1 --size 1000x640
          --script ${CMAKE_CURRENT_SOURCE_DIR}/app/editor/scripts/window_session.isoemp)
if(ISOEMP_SANITIZE MATCHES "address")
  # In a real X window, GLX loads Mesa's DRI driver and unloads it before the process ends:
  # LeakSanitizer then finds the driver's last blocks (112 bytes) under "<unknown module>",
  # which no suppression can name. These three keep every address check, without leak checks.
  set_tests_properties(GlfwWindowContext.UnderXvfb EditorWindow.UnderXvfb
                       EditScript.InAWindowUnderXvfb PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:allocator_may_return_null=1:strict_string_checks=1")
endif()

# The README's main job, run once for the Timing tests, which read its folder.
set(ISOEMP_MAIN_JOB_RESULTS ${CMAKE_CURRENT_BINARY_DIR}/main_job_results)
add_test(NAME Timing.MainJobResults
         COMMAND isoemp run ${CMAKE_SOURCE_DIR}/assets/scenes/golf_lwr4.json --quiet --threads 2
                 --out ${ISOEMP_MAIN_JOB_RESULTS})
set_tests_properties(Timing.MainJobResults PROPERTIES FIXTURES_SETUP main_job_results)
set(retime_test_PROPERTIES FIXTURES_REQUIRED main_job_results
    ENVIRONMENT ISOEMP_MAIN_JOB_RESULTS=${ISOEMP_MAIN_JOB_RESULTS})
foreach(name cli_test run_test import_test experiment_test edit_test batch_command_test check_test
             robot_gallery_test bad_input_test concurrent_run_test degenerate_input_test
             export_test retime_test)
  isoemp_test(${name} app/cli/${name}.cpp support/cli_runner.cpp)
  target_compile_definitions(${name} PRIVATE ISOEMP_CLI="$<TARGET_FILE:isoemp>")
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(${name} isoemp)
endforeach()
target_sources(import_test PRIVATE engine/demonstration/c3d_writer.cpp)
target_compile_definitions(batch_command_test PRIVATE ISOEMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The batch's index.html in a real browser (Debian's chromium, headless).
find_program(CHROMIUM chromium)
target_compile_definitions(batch_command_test PRIVATE
  ISOEMP_CHROMIUM="$<$<BOOL:${CHROMIUM}>:${CHROMIUM}>")
target_link_libraries(batch_command_test PRIVATE libisoemp_render)
target_compile_definitions(bad_input_test PRIVATE
  ISOEMP_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
target_sources(edit_test PRIVATE support/golden_image.cpp app/cli/edit_script_test.cpp
  app/editor/capture_files.cpp engine/demonstration/c3d_writer.cpp)
target_sources(robot_gallery_test PRIVATE support/golden_image.cpp)
target_link_libraries(robot_gallery_test PRIVATE libisoemp_render)
target_compile_definitions(robot_gallery_test PRIVATE ISOEMP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_link_libraries(edit_test PRIVATE libisoemp_render)
target_compile_definitions(edit_test PRIVATE ISOEMP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

# Every fuzz target's regression inputs (inputs that once crashed, minimized) and seeds,
# replayed without libFuzzer (tests/fuzz/replay_main.cpp).
foreach(target c3d trc bvh csv scene urdf mesh batch joints)
  add_executable(fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE libisoemp libisoemp_batch)
  target_compile_definitions(fuzz_replay_${target} PRIVATE ISOEMP_ASSETS_DIR="${ISOEMP_ASSETS_DIR}"
                             ISOEMP_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds")
  add_test(NAME FuzzReplay.${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target}
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/${target})
endforeach()

# ROS: joint_trajectory.yaml read as `ros2 topic pub` reads it (PyYAML of Debian's python3).
find_program(ISOEMP_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME RosExport.PyYamlReadsTheJointTrajectoryMessage
         COMMAND ${ISOEMP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/ros/joint_trajectory_layout_test.py
                 $<TARGET_FILE:isoemp> ${ISOEMP_ASSETS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ros_layout)

# Install: a temporary prefix, a shipped scene from another folder, an outside find_package
# project; and the Debian package (label "package").
add_test(NAME Install.PrefixSceneAndFindPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
add_test(NAME Install.DebianPackage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/install/deb_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/deb_test)
set_tests_properties(Install.DebianPackage PROPERTIES LABELS package)

# The Python module under Debian's interpreter it was built for, through pytest.
if(TARGET isoemp_python)
  add_test(NAME Python.Module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(Python.Module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${ISOEMP_PYTHON_DIR};ISOEMP_CLI=$<TARGET_FILE:isoemp>;ISOEMP_ASSETS_SOURCE=${ISOEMP_ASSETS_DIR};ISOEMP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()

# The command reference (docs/commands.md) against --help; defaults and examples; the man
# page (help2man).
add_test(NAME Help.ReadmeCommandsMatchHelp
         COMMAND ${ISOEMP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/app/cli/help_test.py
                 $<TARGET_FILE:isoemp> ${CMAKE_SOURCE_DIR}/docs/commands.md ${ISOEMP_MAN_PAGE})

# Every relative link and anchor of README.md and the user guide (docs/) resolves.
add_test(NAME Docs.LinksResolve
         COMMAND ${ISOEMP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/links_test.py
                 ${CMAKE_SOURCE_DIR})
