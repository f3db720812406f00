#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// oit-spirv: 1.5
// SPIR-V 1.5 because of gl_HelperInvocation: in 1.6 it becomes the volatile form that llvmpipe
// (Mesa 22.3) cannot compile; in 1.5 both llvmpipe and NVIDIA take it.
#define OIT_AGGREGATED_COUNTER
#include "linked_list/build.glsl"
