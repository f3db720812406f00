// linked-list: the talk's per-pixel linked lists (McKee, AMD 2011). A head-pointer image cleared
// to end-of-list, a node buffer of {color, depth, next}, one global atomic counter; a resolve
// that walks, sorts and composites each pixel's list. With nodes_per_pixel=0 and array_size=0 it
// is oitbench's reference: sized from the exact fragment count, nothing dropped. With tail=1
// what finds no node is blended unsorted behind the list (techniques/tail.hpp).
#pragma once

#include <memory>
#include <optional>

#include "techniques/linked_list/paged_list.hpp"
#include "techniques/resolve_pass.hpp"
#include "techniques/tail.hpp"
#include "techniques/technique.hpp"

namespace oit {

// The knobs of the list family: node capacity, the resolve's per-pixel limit, tail blending.
std::vector<Knob> linked_list_knobs();
// nodes_per_pixel=auto: the pool follows the GPU's count of the last frame.
inline constexpr int kAutoNodes = -1;
// Sized from the exact fragment count, every fragment composited: the reference mode.
Knobs linked_list_lossless();
// The nodes (and pages) are reached by device address: a pool may exceed maxStorageBufferRange.
Requirement linked_list_address_need();

// aggregated: linked-list-aggregated (techniques/linked_list_aggregated/), whose fragments take
// their nodes with one atomic a subgroup; else one atomic a fragment.
class LinkedList : public Technique {
 public:
  explicit LinkedList(bool aggregated = false) : aggregated_(aggregated) {}
  void allocate(const Gpu& gpu, const TechniqueSetup& setup) override;
  void record(FrameRecorder& frame) override;
  TechniqueStats collect(const Gpu& gpu) override;

 private:
  std::string build_shader(bool multisampled) const;
  bool aggregated_;
  void make_nodes();  // the node pool at pool_.capacity, and its address in the params
  MemoryLedger* memory_ = nullptr;
  bool tail_ = false;
  TailTargets tail_targets_;
  Image heads_;
  Buffer nodes_, params_;
  Counters counters_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline build_;
  ResolvePass resolve_;
  std::unique_ptr<PagedList> paged_;  // page > 1: the paged list in place of all of this
  FollowedPool pool_;                 // of nodes
};

}  // namespace oit
