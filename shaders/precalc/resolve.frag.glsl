#version 460
#extension GL_GOOGLE_include_directive : require
// PreCalc resolve: the pixel's fragments lie contiguously at its offset; sort and composite.
#include "common/oit.glsl"
#include "precalc/precalc.glsl"

layout(location = 0) out vec4 out_color;

void main() {
  const ivec2 pixel = ivec2(gl_FragCoord.xy);
  const uint first = offsets[pixel_index(pixel)];
  const uint last = min(first + imageLoad(counts, pixel).r, uint(fragments.length()));
  vec4 acc;
  uint left_out;  // none: the array holds every counted fragment
  OIT_RESOLVE(i, first, i < last, make_key(fragments[i].depth, fragments[i].color, i), i + 1u, 0u,
              acc, left_out)
  out_color = acc;
}
