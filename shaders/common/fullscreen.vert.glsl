#version 460
// One triangle covering the screen, for resolve and composite passes, at depth kDepth (the
// binned resolve's passes are depth-tested against their bin; common/register_sort.glsl).
layout(constant_id = 0) const float kDepth = 0.0;
void main() {
  vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
  gl_Position = vec4(uv * 2.0 - 1.0, kDepth, 1.0);
}
