#pragma once
// The C++ side of the C++/GLSL contract (shaders/contract/): the same files compiled as C++, so
// every uniform block is a struct with the std140 layout the shaders read, and every binding
// point, unit and work-group size is one constant both languages share. GLSL's vector and
// matrix types become std140-aligned value types here; the offsets are checked against the
// driver's by tests/gl/contract_test.cpp.
#include <cstddef>

namespace sky::contract {

using uint = unsigned int;
struct alignas(8) vec2 {
  float v[2];
  float& operator[](size_t i) { return v[i]; }
  float operator[](size_t i) const { return v[i]; }
};
struct alignas(8) ivec2 {
  int v[2];
  int& operator[](size_t i) { return v[i]; }
  int operator[](size_t i) const { return v[i]; }
};
struct alignas(16) vec4 {
  float v[4];
  float& operator[](size_t i) { return v[i]; }
  float operator[](size_t i) const { return v[i]; }
};
struct alignas(16) ivec4 {
  int v[4];
  int& operator[](size_t i) { return v[i]; }
  int operator[](size_t i) const { return v[i]; }
};
struct alignas(16) mat3 {  // std140: three columns, each padded to a vec4
  vec4 col[3];
};
struct alignas(16) mat4 {  // column-major
  vec4 col[4];
};

#define SKY_CONTRACT_CPP 1
#define SKY_STRUCT(name) struct alignas(16) name {
#define SKY_END_STRUCT(name) };
#define SKY_BLOCK(name, binding_point) \
  struct alignas(16) name {             \
    static constexpr int kBinding = binding_point;
#define SKY_END_BLOCK(name, instance) };
#define SKY_MEMBER(type, name) type name;
#define SKY_ARRAY(type, name, count) type name[count];

#include "../../../shaders/contract/bindings.glsl"
#include "../../../shaders/contract/enums.glsl"
#include "../../../shaders/contract/lut_shapes.glsl"
#include "contract/block_files.inc"

#undef SKY_STRUCT
#undef SKY_END_STRUCT
#undef SKY_BLOCK
#undef SKY_END_BLOCK
#undef SKY_MEMBER
#undef SKY_ARRAY

// A compute dispatch's group count along an axis of n invocations.
constexpr unsigned groups(int n, int group_size) { return static_cast<unsigned>((n + group_size - 1) / group_size); }

}  // namespace sky::contract
