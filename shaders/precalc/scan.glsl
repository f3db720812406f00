// Work-efficient exclusive prefix sum over the per-pixel counts, in three phases (ScanPush):
// 0: each workgroup scans kScanBlock pixels and writes its sum; 1: one workgroup scans the block
// sums in chunks with a running carry and writes the total; 2: each pixel adds its block's
// offset. Within a workgroup the scan uses subgroup inclusive adds plus one pass over the
// subgroup sums; OIT_SCAN_SHARED_MEMORY selects a shared-memory scan for devices without
// subgroup arithmetic.
#include "precalc/precalc.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform ScanBlock { ScanPush scan; };

shared uint partial[kScanBlock + 1u];

// Exclusive prefix of v over the workgroup; `total` is the workgroup's sum.
uint block_exclusive_scan(uint v, out uint total) {
  const uint lid = gl_LocalInvocationIndex;
#ifdef OIT_SCAN_SHARED_MEMORY
  partial[lid] = v;
  barrier();
  for (uint offset = 1u; offset < kScanBlock; offset <<= 1u) {
    const uint t = lid >= offset ? partial[lid - offset] : 0u;
    barrier();
    partial[lid] += t;
    barrier();
  }
  total = partial[kScanBlock - 1u];
  const uint exclusive = partial[lid] - v;
#else
  const uint inclusive = subgroupInclusiveAdd(v);
  if (gl_SubgroupInvocationID == gl_SubgroupSize - 1u) partial[gl_SubgroupID] = inclusive;
  barrier();
  if (lid == 0u) {  // at most kScanBlock / subgroup size sums
    uint run = 0u;
    for (uint s = 0u; s < gl_NumSubgroups; ++s) {
      const uint t = partial[s];
      partial[s] = run;
      run += t;
    }
    partial[gl_NumSubgroups] = run;
  }
  barrier();
  total = partial[gl_NumSubgroups];
  const uint exclusive = partial[gl_SubgroupID] + inclusive - v;
#endif
  barrier();  // partial is reused by the next call
  return exclusive;
}

void main() {
  const uint lid = gl_LocalInvocationIndex;
  const uint i = gl_WorkGroupID.x * kScanBlock + lid;
  uint total;
  if (scan.phase == 0u) {
    const uint v = i < scan.count ? imageLoad(counts, pixel_of(i)).r : 0u;
    const uint exclusive = block_exclusive_scan(v, total);
    if (i < scan.count) offsets[i] = exclusive;
    if (lid == 0u) blocks[gl_WorkGroupID.x] = total;
  } else if (scan.phase == 1u) {
    uint carry = 0u;
    for (uint base = 0u; base < scan.count; base += kScanBlock) {
      const uint b = base + lid;
      const uint v = b < scan.count ? blocks[b] : 0u;
      const uint exclusive = block_exclusive_scan(v, total);
      if (b < scan.count) blocks[b] = carry + exclusive;
      carry += total;
    }
    if (lid == 0u) counters.total = carry;
  } else if (i < scan.count) {
    offsets[i] += blocks[gl_WorkGroupID.x];
  }
}
