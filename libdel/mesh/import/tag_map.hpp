#pragma once
// Face tags of an imported mesh's boundary triangles, from the names or numbers of their
// groups (Gmsh physical groups, SU2 markers) and the explicit rules of `--tag NAME=TAG`.
// The names of docs/wings.md's tags are known: wing 1, inflow 2, outflow 3, root_wall 4, far_wall
// 5, floor 6, ceiling 7 (exporters write these names).
#include <string>
#include <vector>

#include "libdel/mesh/import/volume_mesh.hpp"

namespace del::meshimport {

/// Name of a docs/wings.md face tag ("wing", ... "ceiling"), or "tag_N" for another tag.
std::string tag_name(int tag);

struct TagRule {
  std::string group;  ///< a group name, or a group number written in decimal
  int tag = 0;        ///< face tag, 1..31
};

/// Parses "NAME=TAG" items (exit 3 naming a malformed one).
std::vector<TagRule> parse_tag_rules(const std::vector<std::string>& items);

struct TagMapping {
  std::vector<int> tri_tags;       ///< face tag of each triangle of the mesh
  std::vector<std::string> lines;  ///< "group 'wing' (412 triangles) -> tag 1 (wing, by name)" for the log
};

/// For each group, in this order: an explicit rule naming it (by name, case-insensitive, or
/// by number); a docs/wings.md name; a name that is a decimal number; an unnamed group's number.
/// A group none of these give a tag, a rule naming no group of the file, and a tag outside
/// 1..31 (node_tags has one bit per tag) are refused with exit 3.
TagMapping map_tags(const VolumeMesh& m, const std::vector<TagRule>& rules);

}  // namespace del::meshimport
