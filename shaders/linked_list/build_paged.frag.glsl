#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// Build pass of the paged list: one atomic add on the pixel's 64-bit head claims a slot of its
// page; the fragment that finds the page full (or none) takes a new page from the global counter
// and exchanges it into the head, keeping slot 0. Concurrent takers each install a page: every
// displaced page's claimed count travels in the header of the page that displaced it, so none
// is lost, only slots left empty.
#include "common/oit.glsl"
#include "common/shading.glsl"
#include "linked_list/paged.glsl"

layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_world;

void main() {
  OIT_TALLY(counters.fragments, 1u)
  const uint pixel = paged_pixel(ivec2(gl_FragCoord.xy));
  const uint64_t claim = atomicAdd(heads[pixel], 1ul << 32);
  uint page = uint(claim & 0xFFFFFFFFul), slot = uint(claim >> 32);
  if (page != 0u && slot < kPage) {
    page -= 1u;
  } else {
    page = atomicAdd(counters.pages, 1u);
    if (page >= paged.capacity) {  // out of pages: dropped, and counted
      atomicAdd(counters.pool_dropped, 1u);
      return;
    }
    const uint64_t old = atomicExchange(heads[pixel], (1ul << 32) | uint64_t(page + 1u));
    HeaderArray(paged.header_address).v[page] =
        PageHeader(uint(old & 0xFFFFFFFFul), min(uint(old >> 32), kPage));
    slot = 0u;
  }
  const uint color = packUnorm4x8(shade(in_normal, in_world));
  SlotArray(paged.slot_address).v[page * kPage + slot] =
      FragmentSlot(color, floatBitsToUint(gl_FragCoord.z));
}
