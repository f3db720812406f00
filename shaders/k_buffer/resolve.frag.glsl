#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
#include "k_buffer/resolve.glsl"
