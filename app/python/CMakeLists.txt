# The Python module `isoemp` (pybind11, numpy in and out), built when Debian's pybind11-dev and
# python3-dev are found. From the build tree: PYTHONPATH=build/app/python /usr/bin/python3.
option(ISOEMP_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev)" ON)
if(NOT ISOEMP_BUILD_PYTHON)
  return()
endif()
# Debian's interpreter, which python3-dev, python3-numpy and pybind11 belong to (a pyenv
# python3 earlier on the PATH has none of them).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "isoemp: no Python module (pybind11-dev and python3-dev not found)")
  return()
endif()

# A shared module takes the static engine in: position-independent code.
set_property(TARGET libisoemp PROPERTY POSITION_INDEPENDENT_CODE ON)
set(ISOEMP_PYTHON_DIR ${CMAKE_BINARY_DIR}/app/python CACHE INTERNAL "")
pybind11_add_module(isoemp_python isoemp_module.cpp)
target_link_libraries(isoemp_python PRIVATE libisoemp nlohmann_json::nlohmann_json)
set_target_properties(isoemp_python PROPERTIES OUTPUT_NAME _isoemp
                      LIBRARY_OUTPUT_DIRECTORY ${ISOEMP_PYTHON_DIR}/isoemp)
configure_file(isoemp/__init__.py ${ISOEMP_PYTHON_DIR}/isoemp/__init__.py COPYONLY)

# Debian's layout: /usr/lib/python3/dist-packages (the .deb); PREFIX/lib/python3/dist-packages
# elsewhere, on PYTHONPATH.
set(ISOEMP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module installs, relative to the prefix")
install(TARGETS isoemp_python LIBRARY DESTINATION ${ISOEMP_PYTHON_INSTALL_DIR}/isoemp)
install(FILES isoemp/__init__.py DESTINATION ${ISOEMP_PYTHON_INSTALL_DIR}/isoemp)
