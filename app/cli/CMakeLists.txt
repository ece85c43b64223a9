add_executable(isoemp
  main.cpp
  number_list.cpp
  core_affinity.cpp
  fk_command.cpp
  ik_command.cpp
  bench_command.cpp
  bench_ik_command.cpp
  bench_run_command.cpp
  run_command.cpp
  render_command.cpp
  import_command.cpp
  experiment_command.cpp
  edit_command.cpp
  check_command.cpp
  export_command.cpp
  retime_command.cpp
  bench_retime_command.cpp
  shipped_assets.cpp
  help_text.cpp
  bench_edit_command.cpp
  bench_scaling_command.cpp
  headless_pictures.cpp
  batch_command.cpp
  bench_batch_command.cpp
)
target_link_libraries(isoemp PRIVATE libisoemp libisoemp_render libisoemp_experiment libisoemp_batch libisoemp_editor nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(isoemp PRIVATE ISOEMP_VERSION="${PROJECT_VERSION}")
# The shipped assets sit at ../share/isoemp from the executable, in the build tree as installed.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/app/share)
file(CREATE_LINK ${ISOEMP_ASSETS_DIR} ${CMAKE_BINARY_DIR}/app/share/isoemp SYMBOLIC)
