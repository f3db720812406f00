#version 460
#extension GL_GOOGLE_include_directive : require
// Pass 6: the lighting at each G-buffer pixel: direct light (Lambert, shadowed by the RSM's
// depth) plus the one-bounce light less what the blockers took; or one of its parts
// (params.view.x: kShadowView*). The background stays where no surface is.
#include "common/frame.glsl"
#include "shadowing/pixel.glsl"

layout(location = 0) out vec4 out_color;

// Whether x is lit: its light-space depth against the RSM's surface there (orthographic).
float lit(vec3 x) {
  const vec4 clip = params.light_view_proj * vec4(x, 1.0);
  const vec2 uv = clip.xy * 0.5 + 0.5;
  const ivec2 t = clamp(ivec2(uv * float(params.counts.w)), ivec2(0), ivec2(params.counts.w - 1u));
  const vec4 first = texelFetch(rsm[0], t, 0);
  if (first.w == 0.0) return 1.0;
  return dot(x - first.xyz, params.light.xyz) >= -params.eye.w ? 1.0 : 0.0;
}

void main() {
  const uvec2 p = uvec2(gl_FragCoord.xy);
  const vec4 x = texelFetch(gbuffer[0], ivec2(p), 0);
  if (x.w == 0.0) {
    out_color = vec4(frame.background.rgb, 1.0);
    return;
  }
  const vec3 n = texelFetch(gbuffer[1], ivec2(p), 0).xyz;
  const vec3 albedo = texelFetch(gbuffer[2], ivec2(p), 0).rgb;
  const float ambient = params.light.w;
  const vec3 direct =
      albedo * (ambient + (1.0 - ambient) * max(dot(n, params.light.xyz), 0.0) * lit(x.xyz));
  const vec3 e = indirect[pixel_index(p)].rgb;
  const vec3 b = blocked[pixel_index(p)].rgb;
  vec3 rgb = direct + albedo * (e - b);
  if (params.view.x == kShadowViewDirect) rgb = direct;
  if (params.view.x == kShadowViewIndirect) rgb = albedo * e;
  if (params.view.x == kShadowViewBlocked) rgb = albedo * (e - b);
  if (params.view.x == kShadowViewDifference) rgb = albedo * b;
  out_color = vec4(clamp(rgb, 0.0, 1.0), 1.0);
}
