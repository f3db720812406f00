#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
#define OIT_MOMENTS 6
#define OIT_TRIGONOMETRIC
#include "moment_based/generate16.glsl"
