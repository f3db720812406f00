// How a frame is recorded: techniques name their passes and the harness records around them.
// Each pass is timed from the stamp that ends the pass before it, which is also the frame's
// barrier between the two (PassTimer), so every command of a frame lies in a named pass and no
// technique places a timestamp or a barrier between passes. The harness also owns the frame
// targets' layouts: a pass says how it uses the opaque depth and finds it so.
//
// The frame contract: the opaque pass leaves `targets.color` holding the opaque image in
// COLOR_ATTACHMENT_OPTIMAL; the technique's composite passes blend onto it; the harness resolves
// it afterwards when multisampled. Pipelines that render with the targets take
// samples = targets.samples.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>
#include <vulkan/vulkan_raii.hpp>

#include "harness/gpu.hpp"
#include "harness/pass_timer.hpp"
#include "harness/pipeline.hpp"
#include "harness/scene_gpu.hpp"
#include "harness/targets.hpp"

namespace oit {

// How a pass uses the opaque depth: as the depth attachment (tested, never written by
// transparent passes), or read as a texture (kSampledDepthLayout) by shaders that test it
// themselves.
enum class OpaqueDepth { kAttachment, kSampled };

// How a pass uses one of the technique's own images (FrameRecorder::use), and whether what the
// image holds is kept into that use or discarded (it is cleared or overwritten whole).
enum class ImageUse { kColorAttachment, kDepthAttachment, kSampled, kTransferDst };
enum class Contents { kKeep, kDiscard };

// A pass that draws the transparent geometry once with `pipeline` (technique set: `set`).
struct GeometryPass {
  const Pipeline* pipeline;
  vk::DescriptorSet set;
  // The technique's own color attachments: a cleared one starts from UNDEFINED, a loaded one from
  // where a geometry pass left it; both are left shader-readable (SHADER_READ_ONLY_OPTIMAL).
  std::vector<ColorTarget> colors = {};
  // kAttachment tests against the opaque depth as the attachment (multisampled: the shader tests
  // each sample, reading it as a texture; common/msaa.glsl); kSampled gives no depth attachment.
  OpaqueDepth depth = OpaqueDepth::kAttachment;
  std::function<void(vk::CommandBuffer)> before = {};  // first in the pass: clears, uniforms
  // Drawn onto the frame's color too (its first attachment, loaded: blended over the opaque
  // image), with the opaque depth as the attachment at every sample count (fixed-function
  // tests per sample, as the color is per sample): plain blending, MSAA included.
  bool onto_frame_color = false;
};

class FrameRecorder {
 public:
  // `wait` submits what `cmd` holds, waits for it and begins `cmd` again; empty where the frame
  // cannot wait.
  FrameRecorder(const Gpu& gpu, const SceneGpu& scene, const FrameTargets& targets, Extent extent,
                PassTimer& timer, vk::CommandBuffer cmd, std::function<void()> wait = {});

  const Gpu& gpu() const { return gpu_; }
  const SceneGpu& scene() const { return scene_; }
  const FrameTargets& targets() const { return targets_; }
  Extent extent() const { return extent_; }

  // A pass of any shape: `body` records it. With `depth` the opaque depth is in that use first;
  // without, as the pass before left it.
  void pass(std::string name, const std::function<void(vk::CommandBuffer)>& body,
            std::optional<OpaqueDepth> depth = std::nullopt);
  void geometry(std::string name, const GeometryPass& pass);
  // One full-screen triangle blending onto the frame's color with `pipeline` (fullscreen.vert).
  void composite(std::string name, const Pipeline& pipeline, vk::DescriptorSet set,
                 const std::function<void(vk::CommandBuffer)>& before = {});
  // Passes "<name> 0", "<name> 1", ... up to `max`, each recorded by body(i). With `again`, the
  // CPU decides after each (but the last at `max`): the frame waits for the GPU (the pass
  // "readback wait", read-backs copied first) and stops once again(i) is false. Returns the count.
  uint32_t repeat(const std::string& name, uint32_t max,
                  const std::function<void(uint32_t, vk::CommandBuffer)>& body,
                  const std::function<bool(uint32_t)>& again = {},
                  std::optional<OpaqueDepth> depth = std::nullopt);
  // Puts the technique's `image` in `use` for what the pass records next: the recorder places
  // the barrier from its last use this frame (none where a pass boundary ordered the two and
  // the layout holds), so a technique places no image barrier of its own. Its first use in a
  // frame discards what it held, as does kDiscard. A geometry pass's colors count as uses
  // (left sampled).
  void use(vk::CommandBuffer cmd, const Image& image, ImageUse use,
           Contents contents = Contents::kKeep);
  // Copies `src` (device, written by this frame's shaders) to the host-visible `dst` before each
  // wait and at the end of the technique's last pass: its counters, read in collect().
  void read_back(const Buffer& src, const Buffer& dst);
  void read_back(const Counters& c) { read_back(c.device, c.host); }
  bool can_wait() const { return bool(wait_); }
  void wait_for_gpu();

  // The harness's: the first pass begins the frame clock; after the technique, its read-backs
  // and the opaque depth's layout are restored in its last pass; end() closes the frame.
  void begin();
  void end_technique();
  void end();

 private:
  void use_depth(vk::CommandBuffer cmd, OpaqueDepth depth);
  void copy_read_backs(vk::CommandBuffer cmd);

  const Gpu& gpu_;
  const SceneGpu& scene_;
  const FrameTargets& targets_;
  Extent extent_;
  PassTimer& timer_;
  vk::CommandBuffer cmd_;
  std::function<void()> wait_;
  OpaqueDepth depth_ = OpaqueDepth::kAttachment;
  std::vector<std::pair<const Buffer*, const Buffer*>> read_backs_;
  struct ImageState {
    ImageUse use;
    uint32_t pass;  // pass_ when it was put there
  };
  std::map<const Image*, ImageState> images_;  // the technique's images used this frame
  uint32_t pass_ = 0;                          // counts the frame's passes
};

}  // namespace oit
