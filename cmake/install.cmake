# cmake --install: the executable, the shipped assets, the engine library with its public
# headers and CMake package, the user guide, desktop entry, icon, bash completion; cpack -G
# DEB (docs/layout.md "Install").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS isoemp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Scenes point at ../robots and ../demos: the folder keeps its layout.
install(DIRECTORY ${ISOEMP_ASSETS_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/isoemp)

# The engine (libisoemp): isoemp::engine, headers under include/isoemp/<room>/.
set(ISOEMP_ENGINE_ROOMS common kinematics ik demonstration policy geometry collision dynamics
                        cost optim scene report)
set_target_properties(libisoemp PROPERTIES EXPORT_NAME engine)
set_property(TARGET libisoemp PROPERTY INTERFACE_INCLUDE_DIRECTORIES
             $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/engine>)
install(TARGETS libisoemp EXPORT isoempTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/isoemp ${CMAKE_INSTALL_INCLUDEDIR})
foreach(room ${ISOEMP_ENGINE_ROOMS})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/engine/${room}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/isoemp FILES_MATCHING PATTERN "*.h")
endforeach()
set(ISOEMP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/isoemp)
install(EXPORT isoempTargets NAMESPACE isoemp:: DESTINATION ${ISOEMP_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/isoempConfig.cmake.in
  ${CMAKE_BINARY_DIR}/isoempConfig.cmake INSTALL_DESTINATION ${ISOEMP_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/isoempConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/isoempConfig.cmake ${CMAKE_BINARY_DIR}/isoempConfigVersion.cmake
        DESTINATION ${ISOEMP_CMAKE_DIR})

# The man page, from --help by help2man (when installed; scripts/setup.sh installs it).
find_program(HELP2MAN_EXECUTABLE help2man)
if(HELP2MAN_EXECUTABLE)
  set(ISOEMP_MAN_PAGE ${CMAKE_BINARY_DIR}/isoemp.1)
  add_custom_command(OUTPUT ${ISOEMP_MAN_PAGE}
    COMMAND bash ${CMAKE_SOURCE_DIR}/packaging/make_man.sh $<TARGET_FILE:isoemp> ${ISOEMP_MAN_PAGE}
    DEPENDS isoemp ${CMAKE_SOURCE_DIR}/packaging/make_man.sh
    COMMENT "Writing the man page isoemp.1 (help2man)")
  add_custom_target(isoemp_man ALL DEPENDS ${ISOEMP_MAN_PAGE})
  install(FILES ${ISOEMP_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# The user guide as the source tree holds it (README.md links docs/), with its pictures.
install(FILES ${CMAKE_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "api" EXCLUDE)

# The desktop's menu and shell.
install(FILES ${CMAKE_SOURCE_DIR}/packaging/isoemp.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/isoemp.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/isoemp.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME isoemp)

# cpack -G DEB: one package; its dependencies are the Debian runtime packages of the
# libraries the program links (dpkg-shlibdeps), plus what it runs (gnuplot for experiments).
set(CPACK_PACKAGE_NAME isoemp)
set(CPACK_PACKAGE_VENDOR "isoemp")
set(CPACK_PACKAGE_CONTACT "isoemp maintainers <isoemp@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Maps a human demonstration onto a robot arm (ISOEMP): editor and command line")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The Python module needs Debian's python3 (3.11, the ABI it is built for) and numpy.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
# cpack and `make install` install what is built; they never build (the test suite runs cpack
# beside other tests; build first: cmake --build build).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)
include(CPack)
