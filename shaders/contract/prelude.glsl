// The contract between the engine's C++ and its GLSL: uniform blocks, binding points and work-group
// sizes written once (this folder) and compiled by both languages. GLSL reads these macros;
// C++ (engine/src/contract/contract.h) defines SKY_CONTRACT_CPP and its own versions, which
// declare the same blocks as std140-compatible structs, and engine/src/contract/reflection.h
// lists their members for the test that compares every offset with the driver's
// (tests/gl/contract_test.cpp).
//
// Rules that keep the two layouts equal: members are float, int, uint, vec2, ivec2, vec4,
// ivec4, mat3, mat4, arrays of vec4/ivec4 and arrays of SKY_STRUCTs; no vec3 and no scalar
// arrays (std140 pads both where C++ does not).
#ifndef SKY_CONTRACT_CPP
#define SKY_STRUCT(name) struct name {
#define SKY_END_STRUCT(name) };
#define SKY_BLOCK(name, binding_point) layout(std140, binding = binding_point) uniform name {
#define SKY_END_BLOCK(name, instance) } instance;
#define SKY_MEMBER(type, name) type name;
#define SKY_ARRAY(type, name, count) type name[count];
#endif
