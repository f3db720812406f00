// Set 0: the harness's per-frame data, and the per-draw material push constant.
#ifndef OIT_FRAME_GLSL
#define OIT_FRAME_GLSL
#include "common/interface.h"

layout(std140, set = OIT_SET_FRAME, binding = OIT_BINDING_FRAME_DATA) uniform FrameBlock {
  FrameData frame;
};
#endif
