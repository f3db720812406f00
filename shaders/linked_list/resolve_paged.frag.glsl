#version 460
#extension GL_GOOGLE_include_directive : require
// oit-spirv: 1.5
// SPIR-V 1.5: OIT_TALLY reads gl_HelperInvocation (common/oit.glsl says why).
#include "linked_list/resolve_paged.glsl"
