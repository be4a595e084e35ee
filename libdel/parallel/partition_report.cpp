#include "libdel/parallel/partition_report.hpp"

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>
#include <sstream>

#include "libdel/core/error.hpp"

namespace del::par {

const char* to_string(HaloMode mode) { return mode == HaloMode::per_use ? "per-use" : "per-stage"; }

HaloSchedule halo_schedule(int ghost_layers, int mass_sweeps, bool moving, HaloMode mode) {
  DEL_REQUIRE(ghost_layers >= 1 && ghost_layers <= 4,
              "halo schedule: ghost layers must be 1 to 4, got " << ghost_layers);
  DEL_REQUIRE(mass_sweeps >= 0 && mass_sweeps <= 50, "halo schedule: mass sweeps must be 0 to 50, got " << mass_sweeps);
  HaloSchedule s;
  s.ghost_layers = ghost_layers;
  s.mass_sweeps = mass_sweeps;
  s.moving = moving;
  s.mode = mode;
  if (mode == HaloMode::per_use) {
    // flow_solver.cpp: update_primitives (state) in every stage_residual, the Laplacian and the
    // sensor in stages 1-2, the correction dW before every sweep of solve_mass_and_update; once a
    // step the state in stable_time_step and, on a moving mesh, in begin_step.
    s.state_stage12 = 2 + mass_sweeps;
    s.state_stage345 = 1 + mass_sweeps;
    s.scalar_stage12 = 1;
    s.state_step_start = 1 + (moving ? 1 : 0);
    return s;
  }
  DEL_REQUIRE(ghost_layers >= 2, "halo schedule: exchanges once per stage need at least 2 ghost layers, got "
                                     << ghost_layers << " (the dissipation reaches two edges)");
  // Once per stage: the state over all L layers (shared at step start by the time step and the
  // start mass product). The dissipation reaches two edges, so the residual is right on layers
  // 0..L-2; each Jacobi sweep reads its neighbours, so it needs the correction right one layer
  // out and leaves it right one layer less far.
  int extra = 0, right = ghost_layers - 2;
  for (int sweep = 1; sweep <= mass_sweeps; ++sweep) {
    if (right < 1) ++extra, right = ghost_layers;
    --right;
  }
  s.state_stage12 = s.state_stage345 = 1 + extra;
  return s;
}

std::string HaloSchedule::describe() const {
  std::ostringstream os;
  os << state_per_step() << " exchanges of the 5-component state per " << (moving ? "moving-mesh" : "fixed-mesh")
     << " step";
  if (mode == HaloMode::per_use) {
    os << " (before every use of neighbour data, all " << ghost_layers
       << " layer(s) each time; stages 1-2: " << state_stage12 << " each = state, Laplacian, " << mass_sweeps
       << " corrections; stages 3-5: " << state_stage345 << " each = state, " << mass_sweeps << " corrections; "
       << state_step_start << " at the step start: time step" << (moving ? ", start mass product" : "") << ") and "
       << scalar_per_step() << " of the 1-component pressure sensor (stages 1-2)";
  } else {
    os << " (" << state_stage12 << " per stage: the state over all " << ghost_layers << " layers";
    if (state_stage12 > 1)
      os << ", and the correction " << state_stage12 - 1 << " time(s) in the " << mass_sweeps << " Jacobi sweeps";
    os << "; the stencil's reach computed on the ghosts)";
  }
  return os.str();
}

namespace {
Stats stats(const std::vector<double>& v) {
  Stats s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  return s;
}
}  // namespace

double PartitionReport::step_bytes_total() const {
  return 8.0 * static_cast<double>(sent_nodes_total) * (5.0 * schedule.state_per_step() + schedule.scalar_per_step());
}

double PartitionReport::step_bytes_max() const {
  return 8.0 * static_cast<double>(sent_nodes_max) * (5.0 * schedule.state_per_step() + schedule.scalar_per_step());
}

PartitionReport report_partition(const Partition& p, Index n_tets, const HaloSchedule& schedule) {
  DEL_CHECK(static_cast<int>(p.ranks.size()) == p.n_parts,
            "internal error: partition of " << p.n_parts << " parts holds " << p.ranks.size() << " ranks");
  DEL_CHECK(schedule.ghost_layers == p.ghost_layers, "internal error: a schedule for " << schedule.ghost_layers
                                                                                       << " layers on a partition of "
                                                                                       << p.ghost_layers);
  PartitionReport r;
  r.n_parts = p.n_parts;
  r.ghost_layers = p.ghost_layers;
  r.n_nodes = static_cast<Index>(p.owner.size());
  r.n_tets = n_tets;
  r.schedule = schedule;
  const double tets_per_rank = static_cast<double>(n_tets) / p.n_parts;
  std::vector<double> owned, ghosts, share, work;
  for (int k = 0; k < p.n_parts; ++k) {
    const RankPart& rp = p.ranks[static_cast<std::size_t>(k)];
    SlabReport s;
    s.rank = k;
    s.owned = rp.n_owned();
    s.ghosts = rp.n_local() - rp.n_owned();
    s.ghost_share = s.owned > 0 ? static_cast<double>(s.ghosts) / static_cast<double>(s.owned) : 0.0;
    if (schedule.mode == HaloMode::per_stage) {
      s.tets_computed = static_cast<Index>(rp.tet_global.size());
    } else {  // the fluid contract: the tets with an owned node (local_mesh.hpp, touching_owned)
      for (std::size_t t = 0; t < rp.tet_global.size(); ++t) {
        bool touches = false;
        for (int a = 0; a < 4; ++a) touches = touches || rp.tets[4 * t + static_cast<std::size_t>(a)] < rp.n_owned();
        s.tets_computed += touches ? 1 : 0;
      }
    }
    s.work = tets_per_rank > 0 ? static_cast<double>(s.tets_computed) / tets_per_rank : 0.0;
    s.neighbours = static_cast<int>(rp.neighbours.size());
    s.sent_nodes = static_cast<Index>(rp.send.size());
    r.sent_nodes_total += s.sent_nodes;
    r.sent_nodes_max = std::max(r.sent_nodes_max, s.sent_nodes);
    r.messages += s.neighbours;
    owned.push_back(static_cast<double>(s.owned));
    ghosts.push_back(static_cast<double>(s.ghosts));
    share.push_back(s.ghost_share);
    work.push_back(s.work);
    r.slabs.push_back(s);
  }
  r.owned = stats(owned);
  r.ghosts = stats(ghosts);
  r.ghost_share = stats(share);
  r.work = stats(work);
  return r;
}

namespace {
int parse_count(const std::string& item, const std::string& text, int max_parts) {
  int v = 0;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end)
    DEL_FAIL(usage, "--report: '" << item << "' is not a slab count, a range A:B or a range A:B:xK (e.g. 4,8,16 or "
                                  << "2:64 or 4:64:x2)");
  if (v < 1 || v > max_parts)
    DEL_FAIL(usage, "--report: slab count " << v << " in '" << item << "' is outside 1.." << max_parts);
  return v;
}
}  // namespace

std::vector<int> parse_slab_counts(const std::string& spec, int max_parts) {
  std::vector<int> out;
  if (spec.empty() || spec.back() == ',')
    DEL_FAIL(usage, "--report: '" << spec << "' has an empty item (a list is e.g. 4,8,16 or 2:64 or 4:64:x2)");
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::vector<std::string> f;
    std::stringstream is(item);
    std::string part;
    while (std::getline(is, part, ':')) f.push_back(part);
    if (!item.empty() && item.back() == ':') f.push_back("");
    if (f.size() == 1) {
      out.push_back(parse_count(item, f[0], max_parts));
    } else if (f.size() == 2 || f.size() == 3) {
      const int a = parse_count(item, f[0], max_parts), b = parse_count(item, f[1], max_parts);
      if (a > b) DEL_FAIL(usage, "--report: range '" << item << "' runs backwards (" << a << " > " << b << ")");
      int factor = 0;
      if (f.size() == 3) {
        if (f[2].size() < 2 || f[2][0] != 'x')
          DEL_FAIL(usage, "--report: range '" << item << "': the third field is a factor written xK, e.g. 4:64:x2");
        factor = parse_count(item, f[2].substr(1), max_parts);
        if (factor < 2) DEL_FAIL(usage, "--report: range '" << item << "': the factor must be at least 2");
      }
      for (long v = a; v <= b; v = factor ? v * factor : v + 1) out.push_back(static_cast<int>(v));
    } else {
      DEL_FAIL(usage, "--report: '" << item << "' is not a slab count, a range A:B or a range A:B:xK");
    }
  }
  if (out.empty()) DEL_FAIL(usage, "--report: empty list of slab counts (e.g. 4,8,16 or 2:64 or 4:64:x2)");
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string report_json(const std::vector<PartitionReport>& reports, const std::string& mesh_path) {
  using nlohmann::json;
  auto st = [](const Stats& s) { return json{{"min", s.min}, {"mean", s.mean}, {"max", s.max}}; };
  json all = json::array();
  for (const auto& r : reports) {
    json slabs = json::array();
    for (const auto& s : r.slabs)
      slabs.push_back({{"rank", s.rank},
                       {"owned", s.owned},
                       {"ghosts", s.ghosts},
                       {"ghost_share", s.ghost_share},
                       {"tets_computed", s.tets_computed},
                       {"work", s.work},
                       {"neighbours", s.neighbours},
                       {"sent_nodes", s.sent_nodes}});
    const auto& h = r.schedule;
    all.push_back({{"n_parts", r.n_parts},
                   {"ghost_layers", r.ghost_layers},
                   {"owned", st(r.owned)},
                   {"ghosts", st(r.ghosts)},
                   {"ghost_share", st(r.ghost_share)},
                   {"work", st(r.work)},
                   {"messages_per_exchange", r.messages},
                   {"state_exchange",
                    {{"doubles_total", r.state_doubles_total()},
                     {"doubles_max_rank", r.state_doubles_max()},
                     {"bytes_total", 8 * r.state_doubles_total()},
                     {"bytes_max_rank", 8 * r.state_doubles_max()}}},
                   {"schedule",
                    {{"mode", to_string(h.mode)},
                     {"mass_sweeps", h.mass_sweeps},
                     {"moving_mesh", h.moving},
                     {"state_per_stage_1_2", h.state_stage12},
                     {"state_per_stage_3_5", h.state_stage345},
                     {"state_at_step_start", h.state_step_start},
                     {"scalar_per_stage_1_2", h.scalar_stage12},
                     {"state_per_step", h.state_per_step()},
                     {"scalar_per_step", h.scalar_per_step()}}},
                   {"step_bytes_total", r.step_bytes_total()},
                   {"step_bytes_max_rank", r.step_bytes_max()},
                   {"slabs", slabs}});
  }
  json doc{{"mesh", mesh_path},
           {"n_nodes", reports.empty() ? 0 : reports.front().n_nodes},
           {"n_tets", reports.empty() ? 0 : reports.front().n_tets},
           {"reports", all}};
  return doc.dump(1) + "\n";
}

}  // namespace del::par
