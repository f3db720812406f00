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
  uint left_out;
  OIT_RESOLVE_BEGIN(0u)
    for (uint i = first; i < last; ++i)
      OIT_OFFER(make_key(fragments[i].depth, fragments[i].color, i))
  OIT_RESOLVE_END(acc, left_out)
  out_color = acc;
}
