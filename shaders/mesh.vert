#version 330 core
// Lit meshes: robot links, obstacles, markers.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 vertex_color;  // a mesh file's own colours, when it has some
uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;
out vec3 world_position;
out vec3 world_normal;
out vec4 mesh_color;
void main() {
  vec4 w = model * vec4(position, 1.0);
  world_position = w.xyz;
  world_normal = normal_matrix * normal;
  mesh_color = vertex_color;
  gl_Position = view_projection * w;
}
