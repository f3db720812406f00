// precalc: the DX11 SDK OIT11 sample's PreCalc path. Pass 1 counts fragments per pixel; pass 2
// is an exclusive prefix sum over the pixels (compute, subgroup arithmetic where the device has
// it), giving each pixel its offset and the total; pass 3 renders again, each fragment writing
// at its pixel's offset plus a per-pixel atomic slot; the resolve sorts and composites like
// linked-list. The fragment array is sized exactly from a count made when the technique is
// allocated, and grown after any frame that needs more (its drops are counted, the growth too).
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "harness/sync.hpp"
#include "shaders/common/interface.h"
#include "techniques/multisample.hpp"
#include "techniques/resolve_pass.hpp"
#include "techniques/technique.hpp"

namespace oit::precalc {
namespace {

using Usage = vk::BufferUsageFlagBits;
constexpr auto kAllStages = vk::ShaderStageFlagBits::eFragment | vk::ShaderStageFlagBits::eCompute;

class PreCalc : public Technique {
 public:
  void allocate(const Gpu& gpu, const TechniqueSetup& s) override {
    memory_ = &s.memory;  // the fragment array grows after a frame, through the same ledger
    pixels_ = uint32_t(s.extent.pixels());
    samples_ = s.extent.samples;
    blocks_count_ = (pixels_ + shaderio::kScanBlock - 1) / shaderio::kScanBlock;
    const auto image_usage =
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst;
    counts_ =
        s.memory.image(vk::Format::eR32Uint, s.extent.size(), image_usage, "per-pixel counts");
    fill_ = s.memory.image(vk::Format::eR32Uint, s.extent.size(), image_usage, "fill counters");
    offsets_ = s.memory.buffer(pixels_ * 4ull, Usage::eStorageBuffer, "offsets");
    blocks_ = s.memory.buffer(blocks_count_ * 4ull, Usage::eStorageBuffer, "scan blocks");
    counters_ = s.memory.counters(sizeof(shaderio::PrecalcCounters));
    // The fragment array comes once the pipelines exist (resize_fragments, below: the ledger
    // keeps that order); until then its bindings point at offsets_, and no frame reads them.
    std::vector descriptors{
        storage_image(OIT_BINDING_PRECALC_COUNTS, counts_, kAllStages),
        storage_buffer(OIT_BINDING_PRECALC_OFFSETS, offsets_, kAllStages),
        storage_buffer(OIT_BINDING_PRECALC_BLOCKS, blocks_, kAllStages),
        fragments_descriptor(offsets_),
        storage_image(OIT_BINDING_PRECALC_FILL, fill_, kAllStages),
        storage_buffer(OIT_BINDING_PRECALC_COUNTERS, counters_.device, kAllStages)};
    if (samples_ > 1) {  // declared only where written: an unwritten sampler crashes llvmpipe
      descriptors.push_back(coverage_descriptor(offsets_));
      descriptors.push_back(opaque_depth(OIT_BINDING_PRECALC_OPAQUE_DEPTH, s.targets, kAllStages));
    }
    set_ = std::make_unique<DescriptorSet>(gpu, descriptors);
    // Multisampled: no depth attachment in count and fill; each tests every sample itself.
    const bool ms = samples_ > 1;
    const vk::Format depth_format = ms ? vk::Format::eUndefined : kDepthFormat;

    const std::vector layouts{s.scene.frame_layout(), set_->layout()};
    count_ = make_graphics_pipeline(
        gpu, {.fragment = ms ? "precalc/count_ms.frag" : "harness/complexity.frag",
              .set_layouts = layouts,
              .depth_format = depth_format,
              .depth_test = !ms,
              .samples = samples_});
    const auto& sg = gpu.subgroup();
    const bool subgroups = (sg.supportedStages & vk::ShaderStageFlagBits::eCompute) &&
                           (sg.supportedOperations & vk::SubgroupFeatureFlagBits::eArithmetic);
    scan_ = make_compute_pipeline(gpu, subgroups ? "precalc/scan.comp" : "precalc/scan_shared.comp",
                                  layouts, {}, sizeof(shaderio::ScanPush));
    fill_pass_ =
        make_graphics_pipeline(gpu, {.fragment = ms ? "precalc/fill_ms.frag" : "precalc/fill.frag",
                                     .set_layouts = layouts,
                                     .depth_format = depth_format,
                                     .depth_test = !ms,
                                     .samples = samples_});
    const std::string resolve = resolve_shader(
        s, {"precalc/resolve.frag", "precalc/resolve_sample.frag", "precalc/resolve_pixel.frag"});
    resolve_.allocate(gpu, s, {.resolve = resolve, .classify = "precalc/classify.frag"}, layouts,
                      {{OIT_SPEC_SAMPLES, samples_}});

    // Pre-count: the opaque pass, the count pass and the scan, once, to size the array exactly.
    resize_fragments(gpu, 1);
    s.run_frame(gpu, [&](FrameRecorder& frame) {
      frame.read_back(counters_);
      record_count_and_scan(frame);
    });
    resize_fragments(gpu, read_counters().total);
  }

  void record(FrameRecorder& frame) override {
    frame.read_back(counters_);
    record_count_and_scan(frame);
    frame.geometry("fill", {.pipeline = &fill_pass_, .set = set_->set()});
    resolve_.record(frame, set_->set());
  }

  TechniqueStats collect(const Gpu& gpu) override {
    const shaderio::PrecalcCounters c = read_counters();
    TechniqueStats s;
    s.fragments = c.total;
    s.stored = c.composited;  // what the resolve composited, observed
    s.dropped = c.total - std::min(c.total, c.composited);
    s.passes = 2;
    const uint64_t spare = capacity_ - std::min<uint64_t>(capacity_, c.total);  // a scene shrank
    s.unneeded_bytes = spare * (sizeof(shaderio::FragmentSlot) + (samples_ > 1 ? 4 : 0));
    if (c.total > capacity_) {  // the scene grew: the next frame gets an exact array
      resize_fragments(gpu, c.total);
      ++growths_;
    }
    // Lost before the array grew, or in the resolve past kMaxResolveArray per pixel.
    s.counters = {{"array_capacity", capacity_},
                  {"array_growths", growths_},
                  {"dropped_array_full", c.dropped},
                  {"dropped_resolve", c.total - std::min(c.total, c.composited + c.dropped)}};
    return s;
  }

 private:
  // Count pass, then the three scan phases; leaves offsets and counters.total for the fill.
  void record_count_and_scan(FrameRecorder& frame) {
    const auto frag = vk::PipelineStageFlagBits2::eFragmentShader;
    const auto compute = vk::PipelineStageFlagBits2::eComputeShader;
    frame.geometry("count",
                   {.pipeline = &count_, .set = set_->set(), .before = [&](vk::CommandBuffer cmd) {
                      for (const Image* image : {&counts_, &fill_})
                        clear_storage_image(cmd, *image, 0, frag | compute);
                      clear_counters(cmd, counters_.device, frag | compute);
                    }});
    frame.pass("scan", [&](vk::CommandBuffer cmd) {
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *scan_);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *scan_.layout, OIT_SET_FRAME,
                             {frame.scene().frame_set(), set_->set()}, nullptr);
      const shaderio::ScanPush phases[] = {{0, pixels_}, {1, blocks_count_}, {2, pixels_}};
      for (const shaderio::ScanPush& push : phases) {
        cmd.pushConstants(*scan_.layout, vk::ShaderStageFlagBits::eCompute, 0, sizeof(push), &push);
        cmd.dispatch(push.phase == 1 ? 1 : blocks_count_, 1, 1);
        // Between phases; the last one's writes reach the fill through the pass barrier.
        if (push.phase < 2)
          memory_barrier(
              cmd, compute, vk::AccessFlagBits2::eShaderStorageWrite, compute,
              vk::AccessFlagBits2::eShaderStorageRead | vk::AccessFlagBits2::eShaderStorageWrite);
      }
    });
  }

  void resize_fragments(const Gpu& gpu, uint64_t capacity) {
    capacity_ = std::max<uint64_t>(capacity, 1);
    gpu.device().waitIdle();  // the old array may still be bound by a finished frame
    fragments_ = memory_->buffer(capacity_ * sizeof(shaderio::FragmentSlot), Usage::eStorageBuffer,
                                 "fragment array");
    std::vector descriptors{fragments_descriptor(fragments_)};
    if (samples_ > 1) {  // the cost of coverage: 4 more bytes per fragment, beside it
      coverage_ =
          memory_->buffer(capacity_ * sizeof(uint32_t), Usage::eStorageBuffer, "fragment coverage");
      descriptors.push_back(coverage_descriptor(coverage_));
    }
    set_->update(descriptors);
  }

  // The fragment array's binding and (multisampled only) its coverage's, pointed at `buffer`.
  static Descriptor fragments_descriptor(const Buffer& buffer) {
    return storage_buffer(OIT_BINDING_PRECALC_FRAGMENTS, buffer, kAllStages);
  }
  static Descriptor coverage_descriptor(const Buffer& buffer) {
    return storage_buffer(OIT_BINDING_PRECALC_COVERAGE, buffer, kAllStages);
  }

  shaderio::PrecalcCounters read_counters() const {
    return counters_.read<shaderio::PrecalcCounters>();
  }

  MemoryLedger* memory_ = nullptr;
  uint32_t pixels_ = 0, blocks_count_ = 0, samples_ = 1;
  uint64_t capacity_ = 0, growths_ = 0;
  Image counts_, fill_;
  Buffer offsets_, blocks_, fragments_, coverage_;
  Counters counters_;
  std::unique_ptr<DescriptorSet> set_;
  Pipeline count_, scan_, fill_pass_;
  ResolvePass resolve_;
};

}  // namespace

OIT_REGISTER_TECHNIQUE(PreCalc, {.name = "precalc",
                                 .summary = "count, prefix sum, exact per-pixel arrays",
                                 .paper = "DirectX 11 SDK, OIT11 sample (PreCalc)",
                                 .tags = {"talk", "arrays"},
                                 .knobs = {per_pixel_resolve_knob(), sort_knob()},
                                 .lossless = Knobs{},
                                 .passes = {"count", "scan", "fill", "resolve"},
                                 .samples = {1, 2, 4, 8},
                                 .one_sample_at = {binned_sort_one_sample()},
                                 .needs = {per_sample_resolve_need()}});

}  // namespace oit::precalc
