// linked-list-aggregated: the linked list with the Vulkan counterpart of the DX11 append
// counter, which the talk credits with "up to 60% faster than memory counters": the fragments of
// one subgroup take their nodes with a single atomic add (ballot, elected lane, exclusive bit
// count). Everything else is linked-list's.
#include <fmt/format.h>

#include "techniques/linked_list/linked_list.hpp"

namespace oit {
namespace {

class LinkedListAggregated : public LinkedList {
 protected:
  std::string build_shader(bool multisampled, bool tail) const override {
    return multisampled ? "linked_list/build_aggregated_ms.frag"
           : tail       ? "linked_list/build_aggregated_tail.frag"
                        : "linked_list/build_aggregated.frag";
  }
  void check_device(const Gpu& gpu) const override {
    const auto& sg = gpu.subgroup();
    const auto needed =
        vk::SubgroupFeatureFlagBits::eBallot | vk::SubgroupFeatureFlagBits::eArithmetic;
    if (!(sg.supportedStages & vk::ShaderStageFlagBits::eFragment) ||
        (sg.supportedOperations & needed) != needed)
      throw DeviceError(fmt::format(
          "linked-list-aggregated needs subgroup ballot and arithmetic in fragment shaders; {} "
          "offers {} in {}",
          gpu.info().name, vk::to_string(sg.supportedOperations),
          vk::to_string(sg.supportedStages)));
  }
};

}  // namespace

OIT_REGISTER_TECHNIQUE(
    LinkedListAggregated,
    {.name = "linked-list-aggregated",
     .summary = "linked lists whose nodes are taken with one atomic per subgroup",
     .paper = "McKee 2011, with subgroup-aggregated atomics",
     .tags = {"extra", "lists"},
     .knobs = linked_list_knobs(),
     .lossless = linked_list_lossless(),
     .passes = {"clear", "build", "resolve"},
     .samples = {1, 2, 4, 8}});

}  // namespace oit
