// bucket-depth-peeling-adaptive: the adaptive scheme of Liu et al. 2009. A histogram pass ORs one
// bit per occupied depth bin (up to 8 x 128 bins over the pixel's range, logic op on RGBA32UI
// attachments); a fragment's bucket is then the number of occupied bins in front of its own, so
// buckets follow the depth distribution and fragments collide only when they share a bin or
// when more bins are occupied than there are buckets. One more geometry pass than uniform.
#include "techniques/bucket_depth_peeling/bucket_depth_peeling.hpp"

namespace oit {
namespace {

class BucketDepthPeelingAdaptive : public BucketDepthPeeling {
 protected:
  bool adaptive() const override { return true; }
};

}  // namespace

OIT_REGISTER_TECHNIQUE("bucket-depth-peeling-adaptive", BucketDepthPeelingAdaptive,
                       "bucket depth peeling with buckets equalized by a depth histogram pass",
                       bucket_knobs());

}  // namespace oit
