// The one shading model of oitbench: two-sided Lambert plus ambient, premultiplied alpha out.
// Every technique shades its fragments with this function, so techniques differ only in how they
// capture and order fragments. The CPU reference (reference/cpu_rasterizer.cpp) mirrors it.
#ifndef OIT_SHADING_GLSL
#define OIT_SHADING_GLSL
#include "common/frame.glsl"

layout(push_constant) uniform DrawBlock {
  DrawPush draw;
};

vec4 shade(vec3 normal) {
  // Two-sided: transparent surfaces are seen from both sides and are never culled.
  float ndl = abs(dot(normalize(normal), frame.light_dir.xyz));
  float ambient = frame.light_dir.w;
  vec3 rgb = draw.color.rgb * (ambient + (1.0 - ambient) * ndl);
  return vec4(rgb * draw.color.a, draw.color.a);
}
#endif
