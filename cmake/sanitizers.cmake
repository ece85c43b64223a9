# -DISOEMP_SANITIZE=address,undefined or =thread: every target of the build is instrumented.
if(ISOEMP_SANITIZE)
  if(NOT ISOEMP_SANITIZE MATCHES "^(address|undefined|address,undefined|undefined,address|thread)$")
    message(FATAL_ERROR "ISOEMP_SANITIZE: expected address,undefined or thread, got ${ISOEMP_SANITIZE}")
  endif()
  add_compile_options(-fsanitize=${ISOEMP_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ISOEMP_SANITIZE})
  if(ISOEMP_SANITIZE MATCHES "undefined")
    # A UBSan report must fail the test, not scroll by.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  # Debian's orocos-kdl is not instrumented and frees Eigen's aligned blocks with plain free():
  # with Eigen's own aligned malloc in our code, ASan sees a bad-free in KDL LMA's destructor.
  # glibc's malloc is 16-byte aligned already, so Eigen may use it directly.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# -DISOEMP_FUZZ=ON: libFuzzer's coverage in the sources that read outside bytes (engine/
# CMakeLists.txt names them) and the fuzz targets; tests/fuzz links the driver. Not in every
# target: the ASan suite runs from the same tree, and coverage hooks on every edge and compare
# of the optimizer made its tests several times slower for nothing the fuzzers use.
if(ISOEMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISOEMP_FUZZ needs clang (e.g. CXX=clang++-14 CC=clang-14)")
  endif()
  set(ISOEMP_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()
