#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// oit-spirv: 1.5
// SPIR-V 1.5 for gl_HelperInvocation, as build_aggregated.frag.glsl.
#define OIT_AGGREGATED_COUNTER
#define OIT_MSAA
#include "linked_list/build.glsl"
