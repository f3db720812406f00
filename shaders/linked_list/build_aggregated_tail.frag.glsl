#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#define OIT_AGGREGATED_COUNTER
// oit-spirv: 1.5
#define OIT_TAIL
#include "linked_list/build.glsl"
