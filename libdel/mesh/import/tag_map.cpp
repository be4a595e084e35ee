#include "libdel/mesh/import/tag_map.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/core/suggest.hpp"

namespace del::meshimport {
namespace {

// docs/wings.md, "The fluid domain": 1 wing, 2 inflow (x min), 3 outflow (x max), 4 root wall
// (y = 0), 5 far wall (y max), 6 floor (z min), 7 ceiling (z max). "root" and "symmetry" are
// accepted for the root wall, the plane of symmetry of a half-wing case.
const std::vector<std::pair<std::string, int>>& known_names() {
  static const std::vector<std::pair<std::string, int>> names = {{"wing", 1},      {"inflow", 2}, {"outflow", 3},
                                                                 {"root_wall", 4}, {"root", 4},   {"symmetry", 4},
                                                                 {"far_wall", 5},  {"floor", 6},  {"ceiling", 7}};
  return names;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool as_int(const std::string& s, int& v) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && ec == std::errc() && p == s.data() + s.size();
}

}  // namespace

std::string tag_name(int tag) {
  for (const auto& [name, t] : known_names())
    if (t == tag) return name;
  return "tag_" + std::to_string(tag);
}

std::vector<TagRule> parse_tag_rules(const std::vector<std::string>& items) {
  std::vector<TagRule> rules;
  for (const auto& item : items) {
    const auto eq = item.rfind('=');
    TagRule r;
    DEL_REQUIRE(eq != std::string::npos && eq > 0 && as_int(item.substr(eq + 1), r.tag),
                "--tag '" << item << "': expected NAME=TAG with TAG an integer, e.g. --tag farfield=2");
    r.group = item.substr(0, eq);
    DEL_REQUIRE(r.tag >= 1 && r.tag <= 31,
                "--tag '" << item << "': face tags are 1..31 (docs/wings.md: 1 wing ... 7 ceiling)");
    rules.push_back(r);
  }
  return rules;
}

TagMapping map_tags(const VolumeMesh& m, const std::vector<TagRule>& rules) {
  std::map<int, long> count;
  for (int g : m.tri_group) ++count[g];
  std::vector<bool> rule_used(rules.size(), false);
  std::map<int, int> tag_of;
  TagMapping out;
  std::vector<std::string> group_labels;
  for (const auto& [g, n] : count) {
    const auto it = m.group_names.find(g);
    const std::string name = it == m.group_names.end() ? "" : it->second;
    const std::string label = name.empty() ? "group " + std::to_string(g) : "group '" + name + "'";
    group_labels.push_back(name.empty() ? std::to_string(g) : name);
    int tag = 0;
    std::string how;
    for (std::size_t r = 0; r < rules.size() && tag == 0; ++r) {
      int num = 0;
      const bool by_name = !name.empty() && lower(rules[r].group) == lower(name);
      const bool by_number = as_int(rules[r].group, num) && num == g;
      if (by_name || by_number) {
        tag = rules[r].tag;
        rule_used[r] = true;
        how = "--tag " + rules[r].group + "=" + std::to_string(tag);
      }
    }
    if (tag == 0 && !name.empty()) {
      for (const auto& [known, t] : known_names())
        if (lower(name) == known) {
          tag = t;
          how = "by name";
        }
      if (tag == 0 && as_int(name, tag)) how = "name is the number";
    }
    if (tag == 0 && name.empty()) {
      tag = g;
      how = "unnamed group, its number";
    }
    if (tag == 0) {
      std::vector<std::string> candidates;
      for (const auto& kn : known_names()) candidates.push_back(kn.first);
      DEL_FAIL(bad_input,
               m.source << ": " << label << " (" << n << " boundary triangles) has no face tag"
                        << did_you_mean(lower(name), candidates)
                        << "; name it wing, inflow, outflow, root_wall, far_wall, floor or ceiling, or give --tag "
                        << name << "=TAG");
    }
    DEL_REQUIRE(tag >= 1 && tag <= 31, m.source << ": " << label << " gives face tag " << tag
                                                << "; face tags are 1..31 (give --tag "
                                                << (name.empty() ? std::to_string(g) : name) << "=TAG)");
    tag_of[g] = tag;
    std::ostringstream os;
    os << label << " (" << n << " triangles) -> tag " << tag << " (" << tag_name(tag) << ", " << how << ")";
    out.lines.push_back(os.str());
  }
  for (std::size_t r = 0; r < rules.size(); ++r)
    DEL_REQUIRE(rule_used[r], "--tag " << rules[r].group << "=" << rules[r].tag << ": " << m.source
                                       << " has no boundary group of that name or number"
                                       << did_you_mean(rules[r].group, group_labels));
  out.tri_tags.reserve(m.tri_group.size());
  for (int g : m.tri_group) out.tri_tags.push_back(tag_of[g]);
  return out;
}

}  // namespace del::meshimport
