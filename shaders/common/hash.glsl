// A 32-bit integer hash (lowbias32, by Chris Wellons): deterministic noise, the same bits on
// every device (and on the CPU, where reference/visibility.cpp mirrors it).
#ifndef OIT_HASH_GLSL
#define OIT_HASH_GLSL
uint hash(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
#endif
