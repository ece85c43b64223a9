# libFuzzer targets (-DISOEMP_FUZZ=ON, clang): one per entry point that reads outside bytes.
# scripts/fuzz.sh builds and runs them; seeds/ and dict/ hold the seed corpora and the
# dictionaries of the text formats, regressions/ every input that once crashed.
#
# The reader, URDF and mesh targets link only the engine sources they exercise, so that they
# build (with the sanitizers' slow compiles) long before the whole library the scene needs.
find_package(assimp REQUIRED)
set(E ${CMAKE_SOURCE_DIR}/engine)
add_library(isoemp_fuzz_readers STATIC
  ${E}/demonstration/csv_demonstration_reader.cpp ${E}/demonstration/text_table.cpp
  ${E}/demonstration/marker_selection.cpp ${E}/demonstration/trc_reader.cpp
  ${E}/demonstration/c3d_reader.cpp ${E}/demonstration/bvh_reader.cpp
  ${E}/demonstration/demonstration_preparation.cpp ${E}/demonstration/demonstration_loader.cpp)
target_include_directories(isoemp_fuzz_readers PUBLIC ${E})
target_link_libraries(isoemp_fuzz_readers PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)
add_library(isoemp_fuzz_kinematics STATIC
  ${E}/kinematics/robot_model.cpp ${E}/kinematics/forward_kinematics.cpp)
target_include_directories(isoemp_fuzz_kinematics PUBLIC ${E})
target_link_libraries(isoemp_fuzz_kinematics PUBLIC Eigen3::Eigen PRIVATE urdfdom::urdfdom_model)
add_library(isoemp_fuzz_geometry STATIC ${E}/geometry/mesh_file.cpp ${E}/geometry/triangle_mesh.cpp)
target_include_directories(isoemp_fuzz_geometry PUBLIC ${E})
target_link_libraries(isoemp_fuzz_geometry PUBLIC Eigen3::Eigen PRIVATE assimp::assimp)

set(fuzz_lib_c3d isoemp_fuzz_readers)
set(fuzz_lib_trc isoemp_fuzz_readers)
set(fuzz_lib_bvh isoemp_fuzz_readers)
set(fuzz_lib_csv isoemp_fuzz_readers)
set(fuzz_lib_urdf isoemp_fuzz_kinematics)
set(fuzz_lib_mesh isoemp_fuzz_geometry)
set(fuzz_lib_scene libisoemp)
set(fuzz_lib_batch libisoemp_batch)
foreach(target c3d trc bvh csv scene urdf mesh batch)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_lib_${target}})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE ISOEMP_ASSETS_DIR="${ISOEMP_ASSETS_DIR}"
                             ISOEMP_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
endforeach()

# Binary seeds made from the test suite's C3D writer (the C3D test files are generated too).
add_executable(fuzz_make_seeds make_seeds.cpp
               ${CMAKE_SOURCE_DIR}/tests/engine/demonstration/c3d_writer.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(fuzz_make_seeds PRIVATE Eigen3::Eigen)
