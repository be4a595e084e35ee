#include "libdel/io/toml_reader.hpp"

#include <cmath>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/core/suggest.hpp"

namespace del::io {
namespace {

void collect_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      collect_keys(*sub, key, out);
    else
      out.push_back(key);
  }
}

std::string range_text(const Range& r) {
  std::ostringstream os;
  os << (r.lo_open ? "(" : "[") << r.lo << ", " << (r.hi >= 1e300 ? std::string("inf") : std::to_string(r.hi))
     << (r.hi_open ? ")" : "]");
  if (*r.unit) os << ' ' << r.unit;
  return os.str();
}

}  // namespace

TomlReader TomlReader::from_file(const std::string& path) {
  try {
    return TomlReader(toml::parse_file(path), path);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    DEL_FAIL(bad_input, path << ":" << b.line << ":" << b.column << ": " << e.description());
  }
}

TomlReader TomlReader::from_string(const std::string& text, const std::string& name) {
  try {
    return TomlReader(toml::parse(text, name), name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    DEL_FAIL(bad_input, name << ":" << b.line << ":" << b.column << ": " << e.description());
  }
}

const toml::node* TomlReader::find(const std::string& key) const { return table_.at_path(key).node(); }

bool TomlReader::has(const std::string& key) const { return find(key) != nullptr; }

double TomlReader::number(const std::string& key, const Range& range, std::optional<double> fallback) {
  asked_.insert(key);
  const toml::node* n = find(key);
  double v = 0;
  if (!n) {
    DEL_REQUIRE(fallback.has_value(),
                name_ << ": '" << key << "' is missing (a number in " << range_text(range) << ")");
    v = *fallback;
  } else if (auto d = n->value<double>()) {
    v = *d;
  } else {
    DEL_FAIL(bad_input, name_ << ": '" << key << "' must be a number" << (*range.unit ? " in " : "") << range.unit);
  }
  const bool ok = std::isfinite(v) && (range.lo_open ? v > range.lo : v >= range.lo) &&
                  (range.hi_open ? v < range.hi : v <= range.hi);
  DEL_REQUIRE(ok, name_ << ": '" << key << "' = " << v << " is out of range, expected " << range_text(range));
  return v;
}

long TomlReader::integer(const std::string& key, long lo, long hi, std::optional<long> fallback) {
  asked_.insert(key);
  const toml::node* n = find(key);
  long v = 0;
  if (!n) {
    DEL_REQUIRE(fallback.has_value(),
                name_ << ": '" << key << "' is missing (an integer in [" << lo << ", " << hi << "])");
    v = *fallback;
  } else if (n->is_integer()) {
    v = static_cast<long>(*n->value<std::int64_t>());
  } else {
    DEL_FAIL(bad_input, name_ << ": '" << key << "' must be an integer");
  }
  DEL_REQUIRE(v >= lo && v <= hi,
              name_ << ": '" << key << "' = " << v << " is out of range, expected [" << lo << ", " << hi << "]");
  return v;
}

std::string TomlReader::string(const std::string& key, const std::vector<std::string>& allowed,
                               std::optional<std::string> fallback) {
  asked_.insert(key);
  const toml::node* n = find(key);
  std::string v;
  if (!n) {
    DEL_REQUIRE(fallback.has_value(), name_ << ": '" << key << "' is missing (a string)");
    v = *fallback;
  } else if (auto s = n->value<std::string>()) {
    v = *s;
  } else {
    DEL_FAIL(bad_input, name_ << ": '" << key << "' must be a string");
  }
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == v;
    if (!ok) {
      std::ostringstream os;
      for (std::size_t i = 0; i < allowed.size(); ++i) os << (i ? ", " : "") << allowed[i];
      DEL_FAIL(bad_input,
               name_ << ": '" << key << "' = '" << v << "' is not one of: " << os.str() << did_you_mean(v, allowed));
    }
  }
  return v;
}

void TomlReader::finish() const {
  std::vector<std::string> present;
  collect_keys(table_, "", present);
  const std::vector<std::string> known(asked_.begin(), asked_.end());
  for (const auto& k : present)
    DEL_REQUIRE(asked_.count(k), name_ << ": unknown key '" << k << "'" << did_you_mean(k, known));
}

}  // namespace del::io
