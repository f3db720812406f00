#version 460
#extension GL_GOOGLE_include_directive : require
#define OIT_MSAA
#include "precalc/resolve.glsl"
