#version 460
#extension GL_GOOGLE_include_directive : require
#define OIT_SCAN_SHARED_MEMORY
#include "precalc/scan.glsl"
