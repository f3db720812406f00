// Set 0: the harness's per-frame data, and the per-draw material push constant.
#ifndef OIT_FRAME_GLSL
#define OIT_FRAME_GLSL
#include "common/interface.h"

layout(std140, set = OIT_SET_FRAME, binding = OIT_BINDING_FRAME_DATA) uniform FrameBlock {
  FrameData frame;
};

// Entry i of a pixel in a buffer that stores per-pixel arrays layer by layer (entry i of every
// pixel, then entry i + 1), so neighbouring pixels read neighbouring words.
uint layered_index(ivec2 pixel, uint i) {
  return i * frame.extent.w + uint(pixel.y) * frame.extent.x + uint(pixel.x);
}
#endif
