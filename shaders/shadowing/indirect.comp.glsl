#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 4: one-bounce light at each G-buffer pixel from its RSM samples, nothing blocked
// (Dachsbacher and Stamminger's reflective shadow maps).
#include "shadowing/pixel.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  const uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= params.view.y || p.y >= params.view.z) return;
  const vec4 x = texelFetch(gbuffer[0], ivec2(p), 0);
  vec3 sum = vec3(0.0);
  if (x.w != 0.0) {
    const vec3 n = texelFetch(gbuffer[1], ivec2(p), 0).xyz;
    for (uint i = 0u; i < params.counts.z; ++i) {
      const ivec2 s = ivec2(shadow_sample_texel(p, i));
      const vec4 xp = texelFetch(rsm[0], s, 0);
      if (xp.w == 0.0) continue;
      const float k = shadow_bounce(x.xyz, n, xp.xyz, texelFetch(rsm[1], s, 0).xyz);
      sum += k * texelFetch(rsm[2], s, 0).rgb;
    }
  }
  indirect[pixel_index(p)] = vec4(sum, 0.0);
}
