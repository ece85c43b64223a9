# A project outside isoemp that uses the installed engine (tests/app/install/install_test.sh).
cmake_minimum_required(VERSION 3.18)
project(isoemp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(isoemp 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE isoemp::engine)
target_compile_definitions(consumer PRIVATE ASSETS="${isoemp_ASSETS_DIR}")
