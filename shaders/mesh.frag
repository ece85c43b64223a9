#version 330 core
// Hemisphere ambient (sky above, floor below), a key and a fill light, a soft headlight and
// a Blinn-Phong highlight: enough shape cues for a paper figure without shadows.
in vec3 world_position;
in vec3 world_normal;
in vec4 mesh_color;
uniform vec4 color;
uniform int use_vertex_color;  // 1: the mesh's own colours, with color.a as the opacity
uniform vec3 eye;
out vec4 fragment;
void main() {
  vec4 base = use_vertex_color == 1 ? vec4(mesh_color.rgb, mesh_color.a * color.a) : color;
  vec3 n = normalize(world_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(eye - world_position);
  vec3 key = normalize(vec3(0.45, 0.25, 0.85));
  vec3 fill = normalize(vec3(-0.6, -0.5, 0.35));
  vec3 ambient = mix(vec3(0.20, 0.20, 0.22), vec3(0.40, 0.41, 0.44), 0.5 + 0.5 * n.z);
  float diffuse = 0.70 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, fill), 0.0) + 0.15 * max(dot(n, v), 0.0);
  // x^40 as x^32 x^8 by squaring: llvmpipe's pow is an exp2 of a log2 for every pixel.
  float h = max(dot(n, normalize(key + v)), 0.0);
  float h2 = h * h, h4 = h2 * h2, h8 = h4 * h4, h16 = h8 * h8;
  float specular = 0.30 * (h16 * h16 * h8);
  fragment = vec4(base.rgb * (ambient + diffuse) + vec3(specular), base.a);
}
