#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
#define OIT_MOMENTS 4
#define OIT_MOMENTS_16
#include "moment_based/resolve.glsl"
