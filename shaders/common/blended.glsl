// What the blended methods' composites share (weighted blending, the hybrid's tail, moments,
// stochastic transparency): an order-independent sum of premultiplied colors, normalized by its
// own alpha to an average color, covering `coverage` of the pixel; premultiplied out.
#ifndef OIT_BLENDED_GLSL
#define OIT_BLENDED_GLSL
vec4 average_covering(vec4 sum, float coverage) {
  return vec4(sum.rgb / max(sum.a, 1e-5), 1.0) * coverage;
}
#endif
