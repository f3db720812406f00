// Resolve pass of the paged list: walk the head page's claimed slots, then each earlier page's
// (its count from the header of the page after it), through the shared sorts. A cursor is a
// slot index, page * kPage + slot; the count of the cursor's page is walk state, reset by
// paged_first() wherever a sort (re)starts the walk.
#include "common/oit.glsl"
#include "common/register_sort.glsl"
#include "linked_list/paged.glsl"

layout(constant_id = OIT_SPEC_RESOLVE_ARRAY) const uint kArraySize = 64u;
layout(location = 0) out vec4 out_color;

uint g_first = kListEnd, g_first_count = 0u, g_count = 0u;

uint paged_first() {
  g_count = g_first_count;
  return g_first;
}
// Zeros (no page) end the walk, as they do for lanes llvmpipe runs with loads that read zeros.
uint paged_next(uint n) {
  if (n % kPage + 1u < g_count) return n + 1u;
  const PageHeader h = load_header(n / kPage);
  g_count = h.prev_count;
  return h.prev == 0u || h.prev_count == 0u ? kListEnd : (h.prev - 1u) * kPage;
}

void main() {
  const uint64_t head = heads[paged_pixel(ivec2(gl_FragCoord.xy))];
  const uint page = uint(head & 0xFFFFFFFFul);
  g_first_count = min(uint(head >> 32), kPage);
  g_first = page == 0u ? kListEnd : (page - 1u) * kPage;
  OIT_ACC_TYPE acc;
  uint dropped, composited;
  OIT_RESOLVE_SORTED(n, paged_first(), n != kListEnd,
                     make_key(load_slot(n).depth, load_slot(n).color, n), paged_next(n), kArraySize,
                     acc, dropped, composited)
  if (dropped > 0u && oit_tallies()) atomicAdd(counters.resolve_overflow, dropped);
  OIT_TALLY(counters.composited, oit_tallies() ? composited : 0u)
  out_color = oit_output(acc);
}
