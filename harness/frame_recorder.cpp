#include "harness/frame_recorder.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "harness/passes.hpp"
#include "harness/sync.hpp"
#include "shaders/common/interface.h"

namespace oit {
namespace {
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
constexpr auto kShaderRead = vk::ImageLayout::eShaderReadOnlyOptimal;
constexpr auto kFragmentTests = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests;

// A use's layout, the stages and accesses it works in, and its writes.
struct UseScope {
  vk::ImageLayout layout;
  vk::PipelineStageFlags2 stages;
  vk::AccessFlags2 access, writes;
};
UseScope scope(ImageUse use, const Image& image) {
  switch (use) {
    case ImageUse::kColorAttachment:
      return {vk::ImageLayout::eColorAttachmentOptimal, Stage::eColorAttachmentOutput,
              Access::eColorAttachmentRead | Access::eColorAttachmentWrite,
              Access::eColorAttachmentWrite};
    case ImageUse::kDepthAttachment:
      return {vk::ImageLayout::eDepthAttachmentOptimal, kFragmentTests,
              Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite,
              Access::eDepthStencilAttachmentWrite};
    case ImageUse::kSampled:
      return {image.aspect & vk::ImageAspectFlagBits::eDepth ? kSampledDepthLayout : kShaderRead,
              Stage::eFragmentShader,
              Access::eShaderSampledRead,
              {}};
    case ImageUse::kTransferDst:
      return {vk::ImageLayout::eTransferDstOptimal, Stage::eTransfer, Access::eTransferWrite,
              Access::eTransferWrite};
  }
  throw std::logic_error("unknown image use");
}
// Whatever an earlier frame did with an image: what its first use this frame waits for.
constexpr auto kAnyUseStages =
    Stage::eColorAttachmentOutput | kFragmentTests | Stage::eFragmentShader | Stage::eTransfer;
constexpr auto kAnyUseWrites =
    Access::eColorAttachmentWrite | Access::eDepthStencilAttachmentWrite | Access::eTransferWrite;
}  // namespace

FrameRecorder::FrameRecorder(const Gpu& gpu, const SceneGpu& scene, const FrameTargets& targets,
                             Extent extent, PassTimer& timer, vk::CommandBuffer cmd,
                             std::function<void()> wait)
    : gpu_(gpu),
      scene_(scene),
      targets_(targets),
      extent_(extent),
      timer_(timer),
      cmd_(cmd),
      wait_(std::move(wait)) {}

void FrameRecorder::begin() { timer_.begin_frame(cmd_); }

void FrameRecorder::pass(std::string name, const std::function<void(vk::CommandBuffer)>& body,
                         std::optional<OpaqueDepth> depth) {
  timer_.next(cmd_, std::move(name));
  ++pass_;
  if (depth) use_depth(cmd_, *depth);
  body(cmd_);
}

void FrameRecorder::use(vk::CommandBuffer cmd, const Image& image, ImageUse use,
                        Contents contents) {
  const UseScope to = scope(use, image);
  const auto last = images_.find(&image);
  if (last == images_.end()) {
    image_barrier(cmd, image, vk::ImageLayout::eUndefined, to.layout, kAnyUseStages, kAnyUseWrites,
                  to.stages, to.access);
  } else {
    const UseScope from = scope(last->second.use, image);
    const bool discard = contents == Contents::kDiscard;
    // A pass boundary is a full memory barrier (PassTimer): within one pass a write needs its
    // own.
    const bool ordered = last->second.pass != pass_ || (!from.writes && !to.writes);
    if (discard || from.layout != to.layout || !ordered)
      image_barrier(cmd, image, discard ? vk::ImageLayout::eUndefined : from.layout, to.layout,
                    from.stages, from.writes, to.stages, to.access);
  }
  images_[&image] = {use, pass_};
}

void FrameRecorder::use_depth(vk::CommandBuffer cmd, OpaqueDepth depth) {
  if (depth == depth_) return;
  // Read-only depth may still be tested as an attachment, so the sampled layout keeps the
  // fragment tests among its users.
  if (depth == OpaqueDepth::kSampled)
    image_barrier(cmd, targets_.depth, vk::ImageLayout::eDepthAttachmentOptimal,
                  kSampledDepthLayout, kFragmentTests, Access::eDepthStencilAttachmentWrite,
                  Stage::eFragmentShader | kFragmentTests,
                  Access::eShaderSampledRead | Access::eDepthStencilAttachmentRead);
  else
    image_barrier(cmd, targets_.depth, kSampledDepthLayout,
                  vk::ImageLayout::eDepthAttachmentOptimal, Stage::eFragmentShader | kFragmentTests,
                  {}, kFragmentTests,
                  Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite);
  depth_ = depth;
}

void FrameRecorder::geometry(std::string name, const GeometryPass& g) {
  // Multisampled, no depth attachment: the shader tests each sample against the opaque depth
  // (but onto the frame's color, whose samples the fixed-function test matches).
  const bool attachment =
      g.onto_frame_color || (g.depth == OpaqueDepth::kAttachment && targets_.samples == 1);
  std::vector<ColorTarget> colors = g.colors;
  if (g.onto_frame_color) colors.insert(colors.begin(), ColorTarget{.image = &targets_.color});
  pass(
      std::move(name),
      [&](vk::CommandBuffer cmd) {
        if (g.before) g.before(cmd);
        for (const ColorTarget& t : g.colors) {
          const bool cleared = t.load == vk::AttachmentLoadOp::eClear;
          image_barrier(cmd, *t.image, cleared ? vk::ImageLayout::eUndefined : kShaderRead,
                        vk::ImageLayout::eColorAttachmentOptimal, Stage::eFragmentShader, {},
                        Stage::eColorAttachmentOutput,
                        Access::eColorAttachmentWrite | Access::eColorAttachmentRead);
        }
        begin_rendering(
            cmd, extent_.size(), colors,
            attachment ? std::optional(DepthTarget{.image = &targets_.depth}) : std::nullopt);
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, **g.pipeline);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *g.pipeline->layout,
                               OIT_SET_TECHNIQUE, g.set, nullptr);
        scene_.draw(cmd, *g.pipeline->layout, true);
        cmd.endRendering();
        for (const ColorTarget& t : g.colors) {
          image_barrier(cmd, *t.image, vk::ImageLayout::eColorAttachmentOptimal, kShaderRead,
                        Stage::eColorAttachmentOutput, Access::eColorAttachmentWrite,
                        Stage::eFragmentShader, Access::eShaderSampledRead);
          images_[t.image] = {ImageUse::kSampled, pass_};
        }
      },
      attachment ? OpaqueDepth::kAttachment : OpaqueDepth::kSampled);
}

void FrameRecorder::composite(std::string name, const Pipeline& pipeline, vk::DescriptorSet set,
                              const std::function<void(vk::CommandBuffer)>& before) {
  pass(std::move(name), [&](vk::CommandBuffer cmd) {
    if (before) before(cmd);
    const ColorTarget color{.image = &targets_.color};
    begin_rendering(cmd, extent_.size(), {&color, 1}, std::nullopt);
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *pipeline.layout, OIT_SET_FRAME,
                           {scene_.frame_set(), set}, nullptr);
    cmd.draw(3, 1, 0, 0);
    cmd.endRendering();
  });
}

uint32_t FrameRecorder::repeat(const std::string& name, uint32_t max,
                               const std::function<void(uint32_t, vk::CommandBuffer)>& body,
                               const std::function<bool(uint32_t)>& again,
                               std::optional<OpaqueDepth> depth) {
  if (again && !can_wait())
    throw std::logic_error("a loop that decides per pass needs a frame that can wait");
  uint32_t passes = 0;
  for (uint32_t i = 0; i < max; ++i) {
    pass(
        fmt::format("{} {}", name, i), [&](vk::CommandBuffer cmd) { body(i, cmd); }, depth);
    ++passes;
    if (!again || i + 1 == max) continue;  // at the cap there is nothing left to decide
    wait_for_gpu();
    if (!again(i)) break;
  }
  return passes;
}

void FrameRecorder::read_back(const Buffer& src, const Buffer& dst) {
  read_backs_.emplace_back(&src, &dst);
}

void FrameRecorder::copy_read_backs(vk::CommandBuffer cmd) {
  for (const auto& [src, dst] : read_backs_)
    copy_to_host(cmd, *src, *dst, Stage::eAllCommands, Access::eMemoryWrite);
}

void FrameRecorder::wait_for_gpu() {
  if (!wait_) throw std::logic_error("this frame cannot wait for the GPU");
  copy_read_backs(cmd_);
  timer_.next(cmd_, "readback wait");  // ended by the next pass's stamp, in the next submission
  ++pass_;
  wait_();
}

void FrameRecorder::end_technique() {
  copy_read_backs(cmd_);
  read_backs_.clear();
  use_depth(cmd_, OpaqueDepth::kAttachment);
}

void FrameRecorder::end() { timer_.end_frame(cmd_); }

}  // namespace oit
