#pragma once
// The contract's blocks as data: every block's name, binding and size, and every member's
// name, offset, element count and element size, read from the same shaders/contract files by a
// second expansion of their macros. For the test that compares them with the driver's
// std140 offsets (glGetProgramResourceiv), and nothing else.
#include <cstddef>
#include <string>
#include <vector>

#include "contract/contract.h"

namespace sky::contract {

struct Member {
  std::string name;
  size_t offset = 0, count = 1, element_size = 0;  // count > 1: an array of elements
  const std::vector<Member>* fields = nullptr;      // a struct element: its members
};

struct BlockInfo {
  std::string name;
  int binding = 0;
  size_t size = 0;
  std::vector<Member> members;
};

// Every block of the contract, in the order its files are listed in contract.h.
inline std::vector<BlockInfo>& blocks() {
  static std::vector<BlockInfo> all;
  return all;
}

template <class T>
const std::vector<Member>* fieldsOf() {
  return nullptr;
}

#define SKY_STRUCT(name)                                    \
  template <>                                               \
  inline const std::vector<Member>* fieldsOf<name>() {      \
    using Self = name;                                      \
    static const std::vector<Member> m {
#define SKY_END_STRUCT(name) \
  }                          \
  ;                          \
  return &m;                 \
  }
#define SKY_BLOCK(name, binding_point)                                     \
  inline const bool name##_reflected = [] {                                \
    using Self = name;                                                     \
    blocks().push_back({#name, binding_point, sizeof(name), {
#define SKY_END_BLOCK(name, instance) \
  }                                   \
  });                                 \
  return true;                        \
  }();
#define SKY_MEMBER(type, name) {#name, offsetof(Self, name), 1, sizeof(type), fieldsOf<type>()},
#define SKY_ARRAY(type, name, count) {#name, offsetof(Self, name), count, sizeof(type), fieldsOf<type>()},

#include "contract/block_files.inc"

#undef SKY_STRUCT
#undef SKY_END_STRUCT
#undef SKY_BLOCK
#undef SKY_END_BLOCK
#undef SKY_MEMBER
#undef SKY_ARRAY

}  // namespace sky::contract
