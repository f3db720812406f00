// linked-list-aggregated: the linked list with the Vulkan counterpart of the DX11 append
// counter, which the talk credits with "up to 60% faster than memory counters": the fragments of
// one subgroup take their nodes with a single atomic add (ballot, elected lane, exclusive bit
// count). Everything else is linked-list's: the same class, told so.

#include "techniques/linked_list/linked_list.hpp"
#include "techniques/multisample.hpp"
#include "techniques/tail.hpp"

namespace oit::linked_list_aggregated {

OIT_REGISTER_TECHNIQUE(
    LinkedList,
    {.name = "linked-list-aggregated",
     .summary = "linked lists whose nodes are taken with one atomic per subgroup",
     .paper = "McKee 2011, with subgroup-aggregated atomics",
     .tags = {"extra", "lists"},
     .knobs = linked_list_knobs(),
     .lossless = linked_list_lossless(),
     .passes = {"clear", "build", "resolve"},
     .samples = {1, 2, 4, 8},
     .one_sample_at = {tail_one_sample(), binned_sort_one_sample()},
     .needs = joined({linked_list_address_need(),
                      {subgroup_ballot_arithmetic(), "its build's one atomic a subgroup"},
                      per_sample_resolve_need()},
                     tail_needs()),
     .create = [] { return std::make_unique<LinkedList>(/*aggregated=*/true); }});

}  // namespace oit::linked_list_aggregated
