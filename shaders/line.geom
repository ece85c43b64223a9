#version 330 core
// Each segment becomes a screen-space quad `width` pixels wide: thick lines that core
// profiles no longer draw, anti-aliased by the multisampled framebuffer.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 vertex_color[];
uniform vec2 viewport;
uniform float width;
out vec4 segment_color;
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // Clip segments crossing the near plane so that w stays positive.
  float near_a = a.z + a.w, near_b = b.z + b.w;
  if (near_a < 0.0 && near_b < 0.0) return;
  if (near_a < 0.0) a = mix(a, b, near_a / (near_a - near_b));
  if (near_b < 0.0) b = mix(b, a, near_b / (near_b - near_a));
  vec2 sa = a.xy / a.w * viewport;
  vec2 sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (length(d) < 1e-6) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * width / viewport;
  segment_color = vertex_color[0];
  gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
  segment_color = vertex_color[1];
  gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
