#pragma once
// Node roles of a mesh.h5 mesh (docs/mesh.md: node_tags has bit t-1 set when a node lies on a
// boundary face of tag t; docs/wings.md tags: 1 wing, 2..7 tunnel walls and far field).
#include <cstdint>
#include <span>
#include <vector>

#include "libdel/motion/spring_mesh.hpp"

namespace del::motion {

/// Wing-tag nodes prescribed (also where the wing meets a wall: the surface kinematics decide
/// them), any other tagged node fixed, untagged nodes free.
[[nodiscard]] std::vector<NodeRole> roles_from_tags(std::span<const std::int32_t> node_tags, int wing_tag = 1);

}  // namespace del::motion
