# libFuzzer targets (-DISOEMP_FUZZ=ON, clang): one per entry point that reads outside bytes.
# scripts/fuzz.sh builds and runs them; seeds/ and dict/ hold the seed corpora and the
# dictionaries of the text formats, regressions/ every input that once crashed.
#
# Every target links the engine library (the batch target the batch library too).
set(fuzz_lib_batch libisoemp_batch)
foreach(target c3d trc bvh csv scene urdf mesh batch joints)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE libisoemp ${fuzz_lib_${target}})
  target_compile_options(fuzz_${target} PRIVATE ${ISOEMP_FUZZ_COVERAGE})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE ISOEMP_ASSETS_DIR="${ISOEMP_ASSETS_DIR}"
                             ISOEMP_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
endforeach()

# Binary seeds made from the test suite's C3D writer (the C3D test files are generated too).
add_executable(fuzz_make_seeds make_seeds.cpp
               ${CMAKE_SOURCE_DIR}/tests/engine/demonstration/c3d_writer.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(fuzz_make_seeds PRIVATE Eigen3::Eigen)
