# Writes OUTPUT: a C++ file defining isoemp::render::shader_source(name) over every file in
# SHADER_DIR, so that the program never depends on finding shaders/ at run time.
file(GLOB shader_files "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.geom" "${SHADER_DIR}/*.frag")
list(SORT shader_files)
set(body "")
foreach(path ${shader_files})
  get_filename_component(name "${path}" NAME)
  file(READ "${path}" text)
  set(body "${body}  {\"${name}\", R\"isoemp_glsl(${text})isoemp_glsl\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated from shaders/ by cmake/embed_shaders.cmake; do not edit.
#include \"render/shader_sources.h\"

#include <map>

namespace isoemp::render {

const std::string* shader_source(const std::string& name) {
  static const std::map<std::string, std::string> sources{
${body}  };
  const auto it = sources.find(name);
  return it == sources.end() ? nullptr : &it->second;
}

}  // namespace isoemp::render
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
