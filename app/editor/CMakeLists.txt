# The interactive editor (GLFW + Dear ImGui 1.86 from Debian's libimgui-dev).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# Debian's libimgui.a has an OpenGL3 backend with its own loader, which fails under OSMesa: the
# backend's source (shipped among the examples) is compiled against our glad loader instead.
find_file(IMGUI_OPENGL3_BACKEND imgui_impl_opengl3.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends REQUIRED NO_DEFAULT_PATH)
find_path(IMGUI_BACKENDS_DIR imgui_impl_opengl3.h PATHS /usr/include/imgui/backends REQUIRED)

# The editor's state, worker and view math: plain data, no window and no ImGui, tested alone.
add_library(libisoemp_editor_model STATIC
  undo_history.cpp
  editor_document.cpp
  selection.cpp
  optimization_session.cpp
  user_files.cpp
  camera_control.cpp
  view_ray.cpp
  capture_picker.cpp
  typed_path.cpp
  placement.cpp
  resize_handles.cpp
  delivered_timing.cpp
  via_point_phase.cpp
)
target_include_directories(libisoemp_editor_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp_editor_model PUBLIC libisoemp libisoemp_render Threads::Threads)

add_library(isoemp_imgui_opengl3 STATIC ${IMGUI_OPENGL3_BACKEND})
target_compile_definitions(isoemp_imgui_opengl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(isoemp_imgui_opengl3 PRIVATE -include glad/gl.h -w)
target_include_directories(isoemp_imgui_opengl3 PUBLIC ${IMGUI_BACKENDS_DIR})
target_link_libraries(isoemp_imgui_opengl3 PUBLIC PkgConfig::IMGUI PRIVATE isoemp_glad)

# The panels, the 3D view and the platforms (a GLFW window, or OSMesa for screenshots).
add_library(libisoemp_editor STATIC
  property_widgets.cpp
  line_plot.cpp
  file_dialog.cpp
  scene_panel.cpp
  capture_picker_panel.cpp
  run_panel.cpp
  dynamics_playback.cpp
  scene_view.cpp
  editor_app.cpp
  glfw_platform.cpp
  headless_platform.cpp
  editor_host.cpp
  editor_loop.cpp
  editor_script.cpp
  click_targets.cpp
  widget_click.cpp
)
target_include_directories(libisoemp_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(libisoemp_editor
  PUBLIC libisoemp_editor_model PkgConfig::IMGUI  # tests drive ImGui's input
  PRIVATE isoemp_imgui_opengl3 PkgConfig::GLFW nlohmann_json::nlohmann_json)
