// Multisampled capture without a depth attachment: which of a fragment's samples are covered
// and in front of the opaque depth. The shader runs once per pixel (no sample shading); depth at
// each sample comes from the plane of the primitive (gl_FragCoord.z at the pixel center plus its
// screen derivatives), tested against that sample of the opaque depth. gl_SampleMaskIn alone is
// the coverage before depth tests (post-depth coverage is an extension lavapipe lacks).
#ifndef OIT_MSAA_GLSL
#define OIT_MSAA_GLSL
#extension GL_EXT_control_flow_attributes : require

// The standard sample positions of Vulkan (standardSampleLocations), in pixel units.
vec2 standard_sample_position(uint samples, uint s) {
  const vec2 two[2] = vec2[](vec2(0.75, 0.75), vec2(0.25, 0.25));
  const vec2 four[4] =
      vec2[](vec2(0.375, 0.125), vec2(0.875, 0.375), vec2(0.125, 0.625), vec2(0.625, 0.875));
  const vec2 eight[8] = vec2[](vec2(0.5625, 0.3125), vec2(0.4375, 0.6875), vec2(0.8125, 0.5625),
                               vec2(0.3125, 0.1875), vec2(0.1875, 0.8125), vec2(0.0625, 0.4375),
                               vec2(0.6875, 0.9375), vec2(0.9375, 0.0625));
  return samples == 2u ? two[s & 1u] : samples == 4u ? four[s & 3u] : eight[s & 7u];
}

// Bit s: sample s is covered and its depth is in front of the opaque surface's at that sample.
// Call in uniform control flow (derivatives).
uint msaa_coverage(sampler2DMS opaque_depth, uint samples) {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const float z = gl_FragCoord.z, dzdx = dFdx(z), dzdy = dFdy(z);
  uint mask = 0u;
  [[unroll]] for (uint s = 0u; s < 8u; ++s) {
    if (s < samples && (uint(gl_SampleMaskIn[0]) & (1u << s)) != 0u) {
      const vec2 d = standard_sample_position(samples, s) - 0.5;
      const float zs = z + dzdx * d.x + dzdy * d.y;
      if (zs < texelFetch(opaque_depth, p, int(s)).r) mask |= 1u << s;
    }
  }
  return mask;
}
#endif
