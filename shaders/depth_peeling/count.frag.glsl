#version 460
// Counts transparent fragments in front of the opaque depth with an occlusion query: the total
// that depth peeling's unpeeled count is measured against.
layout(early_fragment_tests) in;
layout(location = 0) in vec3 in_normal;  // unused; matches the scene vertex shader
layout(location = 1) in vec3 in_world;   // unused; matches the scene vertex shader
void main() {}
