// A 32-bit integer hash (lowbias32, by Chris Wellons): deterministic noise, the same bits on
// every device and on the CPU (reference/visibility.cpp), which compiles this same definition.
#ifndef OIT_HASH_H
#define OIT_HASH_H
#include "interface.h"  // relative: C++ and GLSL both find it

#ifdef __cplusplus
#define OIT_HASH_INLINE inline
namespace oit::shaderio {
#else
#define OIT_HASH_INLINE
#endif
OIT_HASH_INLINE uint hash(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
#ifdef __cplusplus
}  // namespace oit::shaderio
#endif

#endif  // OIT_HASH_H
