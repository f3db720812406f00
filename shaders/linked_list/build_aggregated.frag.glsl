#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#define OIT_AGGREGATED_COUNTER
#include "linked_list/build.glsl"
