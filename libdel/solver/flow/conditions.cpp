#include "libdel/solver/flow/conditions.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/core/suggest.hpp"
#include "libdel/io/toml_reader.hpp"

namespace del::flowrun {
namespace {

using io::Range;
constexpr double isa_temperature = 288.15;  // K, ISA sea level: the default free-stream temperature

template <class T>
std::optional<double> as_double(const std::optional<T>& v) {
  return v ? std::optional<double>(static_cast<double>(*v)) : std::nullopt;
}

std::string range_text(const Range& r) {
  std::ostringstream os;
  os << (r.lo_open ? "(" : "[") << r.lo << ", " << r.hi << (r.hi_open ? ")" : "]");
  if (*r.unit) os << " " << r.unit;
  return os.str();
}

bool in_range(double v, const Range& r) {
  if (!std::isfinite(v)) return false;
  if (r.lo_open ? v <= r.lo : v < r.lo) return false;
  if (r.hi_open ? v >= r.hi : v > r.hi) return false;
  return true;
}

/// Command-line value, else the file's, else the fallback; the range applies to each source.
/// `required` with no fallback: missing is an error naming both places.
class Sources {
 public:
  explicit Sources(const std::string& file) {
    if (!file.empty()) toml_.emplace(io::TomlReader::from_file(file));
  }
  double number(const char* option, const char* key, std::optional<double> cli, const Range& range,
                std::optional<double> fallback) {
    std::optional<double> from_file;
    if (toml_ && toml_->has(key)) from_file = toml_->number(key, range);  // checks the file's value
    if (cli) {
      DEL_REQUIRE(in_range(*cli, range), "option " << option << " = " << *cli << " is outside " << range_text(range));
      return *cli;
    }
    if (from_file) return *from_file;
    DEL_REQUIRE(fallback.has_value(),
                "option " << option << " (or key '" << key << "' of a --conditions file) is required");
    return *fallback;
  }
  std::optional<std::string> string(const char* key) {
    if (toml_ && toml_->has(key)) return toml_->string(key);
    return std::nullopt;
  }
  [[nodiscard]] bool has(const std::string& key) const { return toml_ && toml_->has(key); }
  void finish() const {
    if (toml_) toml_->finish();
  }

 private:
  std::optional<io::TomlReader> toml_;
};

}  // namespace

const char* kind_name(fluid::BoundaryKind kind) {
  switch (kind) {
    case fluid::BoundaryKind::slip_wall:
      return "slip_wall";
    case fluid::BoundaryKind::moving_wall:
      return "moving_wall";
    case fluid::BoundaryKind::far_field:
      return "far_field";
    case fluid::BoundaryKind::extrapolate:
      return "extrapolate";
  }
  return "?";
}

fluid::BoundaryKind parse_kind(const std::string& name, const std::string& what) {
  const std::vector<std::string> names = {"slip_wall", "moving_wall", "far_field", "extrapolate"};
  for (int k = 0; k < fluid::n_boundary_kinds; ++k)
    if (name == names[static_cast<std::size_t>(k)]) return static_cast<fluid::BoundaryKind>(k);
  DEL_FAIL(bad_input, what << ": unknown boundary kind '" << name << "'" << did_you_mean(name, names)
                           << "; expected slip_wall, moving_wall, far_field or extrapolate");
}

fluid::FreeStream FlowConditions::free_stream() const {
  const double a = alpha_deg * std::numbers::pi / 180.0, v = mach * speed_of_sound;
  fluid::FreeStream s;
  s.rho = density;
  s.u = Eigen::Vector3d(v * std::cos(a), 0.0, v * std::sin(a));
  s.p = pressure();
  return s;
}

double FlowConditions::dynamic_pressure() const {
  const double v = mach * speed_of_sound;
  return 0.5 * density * v * v;
}

std::string FlowConditions::to_toml() const {
  std::ostringstream os;
  os.precision(17);
  os << "steady = " << (steady ? "true" : "false") << "\nmach = " << mach << "\ndensity = " << density
     << "\nspeed_of_sound = " << speed_of_sound << "\ngas = \"" << gas << "\"\ngamma = " << gamma
     << "\nalpha = " << alpha_deg << "\ncfl = " << numerics.cfl << "\nk2 = " << numerics.k2 << "\nk4 = " << numerics.k4
     << "\nmass_sweeps = " << numerics.mass_sweeps << "\nlumped_mass = " << (numerics.lumped_mass ? "true" : "false")
     << "\nresidual_drop = " << residual_drop << "\nmax_steps = " << max_steps << "\nduration = " << duration
     << "\ndt = " << dt << "\nref_area = " << ref_area << "\nref_chord = " << ref_chord << "\n[bc]\n";
  for (const auto& [tag, kind] : bc) os << tag << " = \"" << kind_name(kind) << "\"\n";
  return os.str();
}

FlowConditions resolve_conditions(const FlowRunOptions& o) {
  Sources src(o.conditions);
  FlowConditions c;
  c.steady = o.steady;

  c.mach = src.number("--mach", "mach", o.mach, {0.0, 10.0, true, false, ""}, std::nullopt);
  c.density = src.number("--density", "density", o.density, {0.0, 1e3, true, false, "kg/m^3"}, std::nullopt);

  // Gas: a known name, then gamma (default the gas's) and the speed of sound (given, or from the
  // temperature, a = sqrt(gamma R T)).
  std::string gas = o.gas.empty() ? src.string("gas").value_or("air") : o.gas;
  const GasModel* model = nullptr;
  std::vector<std::string> gas_names;
  for (const auto& g : known_gases) {
    gas_names.emplace_back(g.name);
    if (gas == g.name) model = &g;
  }
  DEL_REQUIRE(model,
              "unknown gas '" << gas << "'" << did_you_mean(gas, gas_names) << "; expected air or r134a (--gas)");
  c.gas = gas;
  c.gamma = src.number("--gamma", "gamma", o.gamma, {1.0, 5.0 / 3.0, true, false, ""}, model->gamma);
  const bool a_given = o.speed_of_sound.has_value() || src.has("speed_of_sound");
  const bool t_given = o.temperature.has_value() || src.has("temperature");
  DEL_REQUIRE(!(a_given && t_given), "give either --speed-of-sound or --temperature, not both");
  const double t =
      src.number("--temperature", "temperature", o.temperature, {0.0, 5000.0, true, false, "K"}, isa_temperature);
  c.speed_of_sound = src.number("--speed-of-sound", "speed_of_sound", o.speed_of_sound,
                                {0.0, 5000.0, true, false, "m/s"}, std::sqrt(c.gamma * model->r_gas * t));
  c.alpha_deg = src.number("--alpha", "alpha", o.alpha_deg, Range::closed(-30.0, 30.0, "deg"), 0.0);

  // Numerics: the CFL's stable range depends on the mass the steps use.
  c.numerics.gamma = c.gamma;
  c.numerics.lumped_mass = o.lumped_mass;
  const bool lumped = c.steady || o.lumped_mass;
  const double cfl_hi = lumped ? cfl_max_lumped : cfl_max_consistent;
  c.numerics.cfl = src.number("--cfl", "cfl", o.cfl,
                              {0.0, cfl_hi, true, false, lumped ? "(lumped mass / local steps)" : "(consistent mass)"},
                              c.steady ? 1.5 : 0.8);
  c.numerics.k2 = src.number("--k2", "k2", o.k2, Range::closed(0.0, 2.0, ""), 0.25);
  c.numerics.k4 = src.number("--k4", "k4", o.k4, Range::closed(0.0, 0.1, ""), 1.0 / 256.0);
  c.numerics.mass_sweeps = static_cast<int>(
      src.number("--mass-sweeps", "mass_sweeps", as_double(o.mass_sweeps), Range::closed(0, 20, ""), 3.0));

  c.residual_drop = src.number("--residual-drop", "residual_drop", o.residual_drop, {0.0, 1.0, true, true, ""}, 1e-5);
  c.max_steps = static_cast<long>(src.number("--max-steps", "max_steps", as_double(o.max_steps),
                                             Range::closed(0, 1e9, "steps"), c.steady ? 5000.0 : 0.0));
  c.duration = src.number("--duration", "duration", o.duration, {0.0, 1e6, false, false, "s"}, 0.0);
  c.dt = src.number("--dt", "dt", o.dt, {0.0, 1e3, true, false, "s"}, 0.0);
  // dt = 0 from the fallback means "stable step"; an explicit 0 is refused by the open range above.
  if (!c.steady)
    DEL_REQUIRE(c.max_steps > 0 || c.duration > 0, "time-accurate run: give --max-steps or --duration (or --steady)");
  if (c.steady) DEL_REQUIRE(c.max_steps > 0, "option --max-steps must be > 0 for a steady run");
  DEL_REQUIRE(o.history_every >= 1, "option --history-every = " << o.history_every << " must be >= 1");
  DEL_REQUIRE(o.progress_every >= 1, "option --progress-every = " << o.progress_every << " must be >= 1");

  c.ref_area = src.number("--ref-area", "ref_area", o.ref_area, Range::positive("m^2"), 0.0);
  c.ref_chord = src.number("--ref-chord", "ref_chord", o.ref_chord, Range::positive("m"), 0.0);

  // Boundary kinds: docs/wings.md defaults (1 wing = moving wall, 2 inflow / 3 outflow = far field,
  // 4-7 tunnel walls = slip walls), then the file's [bc] table, then --bc.
  using fluid::BoundaryKind;
  c.bc = {{1, BoundaryKind::moving_wall}, {2, BoundaryKind::far_field}, {3, BoundaryKind::far_field},
          {4, BoundaryKind::slip_wall},   {5, BoundaryKind::slip_wall}, {6, BoundaryKind::slip_wall},
          {7, BoundaryKind::slip_wall}};
  for (int tag = 0; tag < 100; ++tag) {
    const std::string key = "bc." + std::to_string(tag);
    if (src.has(key)) {
      c.bc[tag] = parse_kind(*src.string(key.c_str()), o.conditions + ": key " + key);
      c.bc_given.insert(tag);
    }
  }
  for (const auto& item : o.bc) {
    const auto eq = item.find('=');
    DEL_REQUIRE(eq != std::string::npos && eq > 0, "option --bc '" << item << "': expected TAG=KIND, e.g. 7=far_field");
    int tag = 0;
    std::size_t used = 0;
    try {
      tag = std::stoi(item.substr(0, eq), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    DEL_REQUIRE(used == eq && tag >= 0,
                "option --bc '" << item << "': tag '" << item.substr(0, eq) << "' is not a non-negative integer");
    c.bc[tag] = parse_kind(item.substr(eq + 1), "option --bc '" + item + "'");
    c.bc_given.insert(tag);
  }
  src.finish();
  return c;
}

}  // namespace del::flowrun
