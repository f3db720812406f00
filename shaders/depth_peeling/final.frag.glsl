#version 460
#extension GL_GOOGLE_include_directive : require
// Lays the accumulated layers over the opaque color (blend: ONE, ONE_MINUS_SRC_ALPHA).
#include "depth_peeling/peeling.glsl"

layout(location = 0) out vec4 out_color;

void main() { out_color = texelFetch(accumulation, ivec2(gl_FragCoord.xy), 0); }
