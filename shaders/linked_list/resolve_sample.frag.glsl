#version 460
#extension GL_GOOGLE_include_directive : require
#define OIT_MSAA
#define OIT_PER_SAMPLE
#include "linked_list/resolve.glsl"
