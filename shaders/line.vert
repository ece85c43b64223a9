#version 330 core
// Polylines (paths, grid, axes) in world coordinates with a colour per vertex. Each segment
// is one instance, drawn as a screen-space quad `width` pixels wide whose corner is
// gl_VertexID (0, 1 at a; 2, 3 at b): thick lines that core profiles no longer draw,
// anti-aliased by the multisampled framebuffer. Made here rather than in a geometry shader,
// which llvmpipe runs on one thread for every primitive.
layout(location = 0) in vec3 position_a;
layout(location = 1) in vec4 color_a;
layout(location = 2) in vec3 position_b;
layout(location = 3) in vec4 color_b;
uniform mat4 view_projection;
uniform vec2 viewport;
uniform float width;
out vec4 segment_color;
void main() {
  vec4 a = view_projection * vec4(position_a, 1.0);
  vec4 b = view_projection * vec4(position_b, 1.0);
  // Clip segments crossing the near plane so that w stays positive; one wholly behind it
  // goes outside the clip volume, where its quad is dropped.
  float near_a = a.z + a.w, near_b = b.z + b.w;
  if (near_a < 0.0 && near_b < 0.0) {
    segment_color = color_a;
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  if (near_a < 0.0) a = mix(a, b, near_a / (near_a - near_b));
  if (near_b < 0.0) b = mix(b, a, near_b / (near_b - near_a));
  vec2 sa = a.xy / a.w * viewport;
  vec2 sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (length(d) < 1e-6) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * width / viewport;
  bool at_a = gl_VertexID < 2;
  vec4 p = at_a ? a : b;
  float side = (gl_VertexID % 2 == 0) ? 1.0 : -1.0;
  segment_color = at_a ? color_a : color_b;
  gl_Position = vec4(p.xy + side * n * p.w, p.zw);
}
