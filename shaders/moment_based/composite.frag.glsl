#version 460
#extension GL_GOOGLE_include_directive : require
#include "moment_based/composite.glsl"
