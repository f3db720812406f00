#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// sort=binned: writes each pixel's bin as its depth (common/register_sort.glsl).
#define OIT_CLASSIFY
#include "linked_list/resolve_paged.glsl"
