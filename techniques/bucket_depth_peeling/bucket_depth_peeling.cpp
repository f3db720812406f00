#include "techniques/bucket_depth_peeling/bucket_depth_peeling.hpp"

#include <fmt/format.h>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"

namespace oit {
namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
constexpr auto kBoundsFormat = vk::Format::eR32G32Sfloat;
constexpr auto kDepthsFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr auto kHistogramFormat = vk::Format::eR32G32B32A32Uint;

vk::PipelineColorBlendAttachmentState blend_max() {
  return blend_op(vk::BlendOp::eMax, vk::BlendFactor::eOne, vk::BlendFactor::eOne);
}

// What the uniform variant needs of the device; the adaptive one adds its histogram's.
std::vector<Requirement> bucket_needs(bool adaptive) {
  using Feature = vk::FormatFeatureFlagBits;
  std::vector<Requirement> needs{
      {blended_target(kBoundsFormat), "its depth bounds"},
      {blended_target(kDepthsFormat), "its buckets"},
      {format_features(vk::Format::eR32Uint, Feature::eStorageImageAtomic), "its colors"}};
  if (adaptive) {
    needs.push_back({logic_op(), "its histogram's bits"});
    needs.push_back(
        {format_features(kHistogramFormat, Feature::eColorAttachment | Feature::eSampledImage),
         "its histogram"});
  }
  return needs;
}

}  // namespace

std::vector<Knob> bucket_knobs() {
  return {{"buckets",
           int(shaderio::kMaxBuckets),
           1,
           int(shaderio::kMaxBuckets),
           "buckets per pixel, 4 per RGBA32F attachment; fewer collide more",
           {2, 4, 8, 16, 32}}};
}

void BucketDepthPeeling::allocate(const Gpu& gpu, const TechniqueSetup& s) {
  const uint32_t max_targets = gpu.limits().maxColorAttachments;
  buckets_ = uint32_t(s.knobs.at("buckets"));
  depth_targets_ = (buckets_ + 3) / 4;
  if (depth_targets_ > max_targets)
    throw DeviceError(
        fmt::format("{} buckets need {} color attachments; {} has {} (at most {} "
                    "buckets)",
                    buckets_, depth_targets_, gpu.info().name, max_targets, 4 * max_targets));
  if (adaptive_) histogram_targets_ = std::min(max_targets, shaderio::kMaxBucketTargets);

  const auto target = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eSampled;
  bounds_ = s.memory.image(kBoundsFormat, s.extent.size(), target, "depth bounds");
  depths_.clear();
  for (uint32_t t = 0; t < depth_targets_; ++t)
    depths_.push_back(
        s.memory.image(kDepthsFormat, s.extent.size(), target, fmt::format("bucket depths {}", t)));
  histogram_.clear();
  for (uint32_t t = 0; t < histogram_targets_; ++t)
    histogram_.push_back(s.memory.image(kHistogramFormat, s.extent.size(), target,
                                        fmt::format("depth histogram {}", t)));
  // The shaders declare the histogram either way; the uniform variant binds a texel there.
  if (!adaptive_)
    unused_histogram_ = s.memory.image(kHistogramFormat, {1, 1}, vk::ImageUsageFlagBits::eSampled,
                                       "unused histogram");
  colors_ = s.memory.image(vk::Format::eR32Uint, s.extent.size(),
                           vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
                           "bucket colors", buckets_);
  counters_ = s.memory.counters(sizeof(shaderio::BucketCounters));
  sampler_ = make_nearest_sampler(gpu);

  const auto frag = vk::ShaderStageFlagBits::eFragment;
  constexpr uint32_t slots = shaderio::kMaxBucketTargets;
  // Slots past the targets in use repeat the last; the shaders never read them.
  std::vector<const Image*> depths, histogram;
  for (uint32_t i = 0; i < slots; ++i) {
    depths.push_back(&depths_[std::min(i, depth_targets_ - 1)]);
    histogram.push_back(adaptive_ ? &histogram_[std::min(i, histogram_targets_ - 1)]
                                  : &unused_histogram_);
  }
  set_ = std::make_unique<DescriptorSet>(
      gpu,
      std::vector{
          opaque_depth(OIT_BINDING_BUCKET_OPAQUE_DEPTH, s.targets, frag),
          sampled_image(OIT_BINDING_BUCKET_BOUNDS, bounds_, kShaderReadLayout, *sampler_, frag),
          sampled_images(OIT_BINDING_BUCKET_HISTOGRAM, histogram, kShaderReadLayout, *sampler_,
                         frag),
          sampled_images(OIT_BINDING_BUCKET_DEPTHS, depths, kShaderReadLayout, *sampler_, frag),
          storage_image(OIT_BINDING_BUCKET_COLORS, colors_, frag),
          storage_buffer(OIT_BINDING_BUCKET_COUNTERS, counters_.device, frag)});

  const std::vector layouts{s.scene.frame_layout(), set_->layout()};
  const SpecConstants constants{{OIT_BUCKET_CONSTANT_BUCKETS, buckets_},
                                {OIT_BUCKET_CONSTANT_HISTOGRAM, histogram_targets_}};
  auto pipeline = [&](std::string shader, vk::Format format, uint32_t targets,
                      vk::PipelineColorBlendAttachmentState blend) {
    GraphicsPipelineDesc d{
        .fragment = std::move(shader), .set_layouts = layouts, .fragment_constants = constants};
    d.color_formats.assign(targets, format);
    d.blends.assign(targets, blend);
    return d;
  };
  bounds_pass_ = make_graphics_pipeline(
      gpu, pipeline("bucket_depth_peeling/bounds.frag", kBoundsFormat, 1, blend_max()));
  if (adaptive_) {
    auto d = pipeline("bucket_depth_peeling/histogram.frag", kHistogramFormat, histogram_targets_,
                      blend_none());
    d.logic_op = vk::LogicOp::eOr;
    histogram_pass_ = make_graphics_pipeline(gpu, d);
  }
  capture_pass_ = make_graphics_pipeline(gpu, pipeline("bucket_depth_peeling/capture.frag",
                                                       kDepthsFormat, depth_targets_, blend_max()));
  color_pass_ = make_graphics_pipeline(
      gpu, pipeline("bucket_depth_peeling/color.frag", kDepthsFormat, 0, blend_none()));
  auto resolve = pipeline("bucket_depth_peeling/resolve.frag", kColorFormat, 1, blend_over());
  resolve.vertex = "common/fullscreen.vert";
  resolve_pass_ = make_graphics_pipeline(gpu, resolve);

  // The uniform variant's stand-in histogram only ever sits in the sampled layout.
  if (!adaptive_)
    gpu.submit_and_wait([&](vk::CommandBuffer cmd) {
      image_barrier(cmd, unused_histogram_, vk::ImageLayout::eUndefined, kShaderReadLayout,
                    Stage::eNone, {}, Stage::eFragmentShader, Access::eShaderSampledRead);
    });
}

void BucketDepthPeeling::record(FrameRecorder& frame) {
  auto clear_to = [](const Image& image, vk::ClearColorValue value) {
    return ColorTarget{.image = &image, .load = vk::AttachmentLoadOp::eClear, .clear = value};
  };
  // Every geometry pass tests the opaque depth in its shader; their targets end shader-readable.
  const auto geometry = [&](std::string name, const Pipeline& pipeline,
                            std::vector<ColorTarget> colors,
                            std::function<void(vk::CommandBuffer)> before = {}) {
    frame.geometry(std::move(name), {.pipeline = &pipeline,
                                     .set = set_->set(),
                                     .colors = std::move(colors),
                                     .depth = OpaqueDepth::kSampled,
                                     .before = std::move(before)});
  };
  frame.read_back(counters_);
  geometry("bounds", bounds_pass_,
           {clear_to(bounds_, vk::ClearColorValue{std::array{-1.0f, -1.0f, 0.0f, 0.0f}})},
           [&](vk::CommandBuffer cmd) {
             clear_counters(cmd, counters_.device, Stage::eFragmentShader);
           });
  if (adaptive_) {
    std::vector<ColorTarget> bins;
    for (const Image& h : histogram_)
      bins.push_back(clear_to(h, vk::ClearColorValue{std::array{0u, 0u, 0u, 0u}}));
    geometry("histogram", histogram_pass_, bins);
  }
  std::vector<ColorTarget> buckets;
  for (const Image& d : depths_)
    buckets.push_back(clear_to(d, vk::ClearColorValue{std::array{0.0f, 0.0f, 0.0f, 0.0f}}));
  geometry("buckets", capture_pass_, buckets);
  geometry("colors", color_pass_, {}, [&](vk::CommandBuffer cmd) {
    clear_storage_image(cmd, colors_, 0, Stage::eFragmentShader);
  });
  frame.composite("resolve", resolve_pass_, set_->set());
}

TechniqueStats BucketDepthPeeling::collect(const Gpu&) {
  const auto c = counters_.read<shaderio::BucketCounters>();
  TechniqueStats s;
  s.fragments = c.total;
  s.stored = std::min(c.stored, c.total);
  s.dropped = c.total - s.stored;
  s.passes = adaptive_ ? 4 : 3;  // bounds, (histogram,) buckets, colors
  const uint64_t overflow = std::min<uint64_t>(c.overflow, s.dropped);
  s.counters = {{"buckets", buckets_}, {"collisions", s.dropped - overflow}};
  if (adaptive_) s.counters.emplace_back("past_last_bucket", overflow);
  return s;
}

OIT_REGISTER_TECHNIQUE(
    BucketDepthPeeling,
    {.name = "bucket-depth-peeling",
     .summary = "sorts fragments into depth buckets held in MRT, one geometry pass",
     .paper = "Liu et al. 2009, Efficient Depth Peeling via Bucket Sort",
     .tags = {"talk", "peeling"},
     .knobs = bucket_knobs(),
     .passes = {"bounds", "buckets", "colors", "resolve"},
     .one_sample_why = "its buckets are single-sampled render targets; per-sample buckets would "
                       "need 4x the attachments the device has",
     .needs = bucket_needs(false),
     .create = [] { return std::make_unique<BucketDepthPeeling>(false); }});
OIT_REGISTER_TECHNIQUE(
    BucketDepthPeeling,
    {.name = "bucket-depth-peeling-adaptive",
     .summary = "bucket depth peeling with buckets equalized by a depth histogram pass",
     .paper = "Liu et al. 2009, Efficient Depth Peeling via Bucket Sort (adaptive)",
     .tags = {"extra", "peeling"},
     .knobs = bucket_knobs(),
     .passes = {"bounds", "histogram", "buckets", "colors", "resolve"},
     .one_sample_why = "its buckets are single-sampled render targets; per-sample buckets would "
                       "need 4x the attachments the device has",
     .needs = bucket_needs(true),
     .create = [] { return std::make_unique<BucketDepthPeeling>(true); }});

}  // namespace oit
