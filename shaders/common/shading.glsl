// The one shading model of oitbench: two-sided Lambert plus ambient, premultiplied alpha out.
// Every technique shades its fragments with this function, so techniques differ only in how they
// capture and order fragments. The CPU reference (reference/cpu_rasterizer.cpp) mirrors it.
#ifndef OIT_SHADING_GLSL
#define OIT_SHADING_GLSL
#include "common/frame.glsl"

layout(push_constant) uniform DrawBlock { DrawPush draw; };

// The material's straight color at a world position. palette=varied (scenes/palette.cpp) turns
// the hue and swings the alpha through the object's space, so its front and back layers differ
// and the order they are composited in shows; uniform (space.w = 0) is one color.
vec4 material_color(vec3 world) {
  if (draw.space.w == 0.0) return draw.color;
  vec3 t = (world - draw.space.xyz) * draw.space.w;  // about [-1, 1] over the object
  float h = fract(draw.variation.x + draw.variation.y * (0.8 * t.x + 0.3 * t.y + 1.1 * t.z));
  vec3 wheel = vec3(abs(h * 6.0 - 3.0) - 1.0, 2.0 - abs(h * 6.0 - 2.0), 2.0 - abs(h * 6.0 - 4.0));
  vec3 rgb = 0.15 + 0.8 * clamp(wheel, 0.0, 1.0);
  float a = draw.color.a + draw.variation.z * sin(2.5 * t.x + 1.5 * t.y - 2.0 * t.z);
  return vec4(rgb, clamp(a, 0.05, 1.0));
}

vec4 shade(vec3 normal, vec3 world) {
  // Two-sided: transparent surfaces are seen from both sides and are never culled.
  float ndl = abs(dot(normalize(normal), frame.light_dir.xyz));
  float ambient = frame.light_dir.w;
  vec4 base = material_color(world);
  vec3 rgb = base.rgb * (ambient + (1.0 - ambient) * ndl);
  return vec4(rgb * base.a, base.a);
}
#endif
