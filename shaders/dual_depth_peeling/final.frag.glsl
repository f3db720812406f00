#version 460
#extension GL_GOOGLE_include_directive : require
// Front over back, then over the opaque color (blend: ONE, ONE_MINUS_SRC_ALPHA).
#include "dual_depth_peeling/dual.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const vec4 f = texelFetch(front, p, 0), b = texelFetch(back, p, 0);
  out_color = f + (1.0 - f.a) * b;
}
