// partition: spanwise slabs of a tetrahedral mesh, with ghost layers, for MPI runs of delrun.
//
// Reads   mesh.h5 (del.mesh/1)
// Writes  part-<N>x<L>.h5 (del.partition/1, docs/partition.md), reused by every run on that mesh;
//         or, with --report, nothing but a report (and its JSON form with --report-json)
// Sample runs:
//   partition mesh.h5 --parts 4 --ghost-layers 1 -o part-4x1.h5
//   partition mesh.h5 --parts 2 --ghost-layers 4 -o part-2x4.h5
//   partition mesh.h5 --report 4:64:x2 --ghost-layers 1 --report-json report.json
#include <cstdio>

#include "libdel/core/error.hpp"
#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"
#include "libdel/parallel/partition_file.hpp"
#include "libdel/parallel/partition_report.hpp"
#include "tools/common/cli.hpp"

namespace {

std::string kib(double bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", bytes / 1024.0);
  return s;
}

void print_report(const del::Log& log, const del::par::PartitionReport& r, bool per_slab) {
  char line[320];
  std::snprintf(line, sizeof line,
                "%6d %8.0f %8.0f %8.0f | %7.0f %7.0f %7.0f | %6.3f %6.3f %6.3f | %5.3f | %5d | %9lld %8s | %9s %9s",
                r.n_parts, r.owned.min, r.owned.mean, r.owned.max, r.ghosts.min, r.ghosts.mean, r.ghosts.max,
                r.ghost_share.min, r.ghost_share.mean, r.ghost_share.max, r.work.max, r.messages,
                static_cast<long long>(r.state_doubles_max()), kib(8.0 * r.state_doubles_max()).c_str(),
                kib(r.step_bytes_max()).c_str(), kib(r.step_bytes_total()).c_str());
  log.result(line);
  if (!per_slab) return;
  for (const auto& s : r.slabs) {
    std::snprintf(
        line, sizeof line,
        "         slab %4d: %8lld owned, %7lld ghosts, share %6.3f, work %5.3f, %d neighbours, %lld nodes sent", s.rank,
        static_cast<long long>(s.owned), static_cast<long long>(s.ghosts), s.ghost_share, s.work, s.neighbours,
        static_cast<long long>(s.sent_nodes));
    log.result(line);
  }
}

}  // namespace

int main(int argc, char** argv) {
  del::cli::Tool tool("partition",
                      "Cuts the mesh into N spanwise slabs (planes y = const, equal node counts) and gives each\n"
                      "rank L layers of ghost nodes copied from its neighbours, with local numbering (owned\n"
                      "nodes first, then ghost layers), local-to-global maps and send/receive lists. With L = 1\n"
                      "ghosts are refreshed before every use of neighbour data; with L = 4 once per stage.\n"
                      "With --report it writes no partition: for each slab count of the list it prints the owned\n"
                      "and ghost nodes per slab (min / mean / max), the ghost share (ghosts / owned), the work of\n"
                      "the busiest rank (tets it computes over global tets / N), the messages per exchange, the\n"
                      "doubles and KiB the busiest rank sends per exchange of a 5-component state, and the KiB\n"
                      "sent per time step by the busiest rank and by all ranks, with the flow's exchange count\n"
                      "per step for L (docs/partition.md, \"Choosing N and L\").",
                      "  partition mesh.h5 --parts 4 --ghost-layers 1 -o part-4x1.h5\n"
                      "  partition mesh.h5 --parts 2 --ghost-layers 4 -o part-2x4.h5\n"
                      "  partition mesh.h5 --report 4:64:x2                  # 4, 8, 16, 32, 64 slabs, L = 1\n"
                      "  partition mesh.h5 --report 2:8,16,32 --ghost-layers 4 --report-json r.json --per-slab\n"
                      "  partition mesh.h5 --report 2,4 --ghost-layers 4 --halo-schedule per-stage");
  std::string mesh_path, out_path, report_spec, json_path, schedule_name = "per-use";
  int parts = 1, layers = 1, sweeps = 3;
  bool per_slab = false, rigid = false;
  auto& app = tool.app();
  app.add_option("mesh", mesh_path, "mesh.h5 (del.mesh/1)")->required()->check(CLI::ExistingFile);
  auto* out_opt = app.add_option("-o,--output", out_path,
                                 "Partition file to write (part-<N>x<L>.h5 by convention); not with --report");
  auto* parts_opt = app.add_option("--parts", parts, "Number of slabs N = MPI ranks of the runs")
                        ->capture_default_str()
                        ->check(CLI::Range(1, 4096));
  app.add_option("--ghost-layers", layers, "Ghost layers L (1 to 4)")->capture_default_str()->check(CLI::Range(1, 4));
  auto* report_opt = app.add_option("--report", report_spec,
                                    "Report for these slab counts instead of writing a partition: a list of counts "
                                    "and ranges, e.g. 4,8,16 or 2:64 (every count) or 4:64:x2 (4, 8, ..., 64)");
  app.add_option("--report-json", json_path, "Also write the report as JSON to this file (docs/partition.md)")
      ->needs(report_opt);
  app.add_flag("--per-slab", per_slab, "With --report: one line per slab too")->needs(report_opt);
  app.add_option("--mass-sweeps", sweeps,
                 "With --report: Jacobi sweeps of the consistent mass per stage, as the run's --mass-sweeps (0 for "
                 "--lumped-mass)")
      ->capture_default_str()
      ->check(CLI::Range(0, 50))
      ->needs(report_opt);
  app.add_option("--halo-schedule", schedule_name,
                 "With --report: when ghosts are refreshed: per-use (before every use of neighbour data, as the "
                 "flow solver does) or per-stage (L >= 2: once per stage, the stencil's reach computed on the ghosts)")
      ->capture_default_str()
      ->check(CLI::IsMember({"per-use", "per-stage"}))
      ->needs(report_opt);
  app.add_flag("--rigid", rigid, "With --report: count the exchanges of a fixed-mesh (rigid-wing) step")
      ->needs(report_opt);
  report_opt->excludes(out_opt)->excludes(parts_opt);
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    if (report_spec.empty() && out_path.empty())
      DEL_FAIL(usage, "partition: give -o part-<N>x<L>.h5 to write a partition, or --report N,... for a report");
    // Parse the slab counts before the mesh is read, so a bad list fails at once.
    const auto counts = report_spec.empty() ? std::vector<int>{} : del::par::parse_slab_counts(report_spec);
    const del::io::InputFile mesh(mesh_path, del::io::schema::mesh);
    const auto m = del::advfront::read_mesh(mesh, del::advfront::MeshParts::volume);
    if (!report_spec.empty()) {
      const auto mode = schedule_name == "per-stage" ? del::par::HaloMode::per_stage : del::par::HaloMode::per_use;
      if (mode == del::par::HaloMode::per_stage && layers < 2)
        DEL_FAIL(usage,
                 "partition: --halo-schedule per-stage needs --ghost-layers 2 or more (the dissipation reaches "
                 "two edges), got "
                     << layers);
      const auto schedule = del::par::halo_schedule(layers, sweeps, !rigid, mode);
      ctx.log.result("partition report: " + mesh_path + ", " + std::to_string(m.nodes.rows()) + " nodes, " +
                     std::to_string(m.tets.rows()) + " tets, L = " + std::to_string(layers) + " ghost layer(s), " +
                     schedule_name + " exchanges");
      ctx.log.result("halo per step: " + schedule.describe());
      ctx.log.result(
          " slabs |    owned min/mean/max     |  ghosts min/mean/max   | ghost share min/mean/max | work  | msgs | "
          "per exchange (rank) | KiB per step: rank, all");
      std::vector<del::par::PartitionReport> reports;
      for (int n : counts) {
        const auto p = del::par::partition_slabs(m.nodes, m.tets, n, layers);
        reports.push_back(del::par::report_partition(p, static_cast<del::Index>(m.tets.rows()), schedule));
        print_report(ctx.log, reports.back(), per_slab);
      }
      if (!json_path.empty()) {
        del::io::write_text_atomically(json_path, del::par::report_json(reports, mesh_path));
        ctx.log.note("report: " + json_path);
      }
      return;
    }
    const del::Timer timer;
    const auto p = del::par::partition_slabs(m.nodes, m.tets, parts, layers);
    del::io::OutputFile out(out_path, del::io::schema::partition, ctx.provenance);
    out.add_input("mesh", mesh);
    del::par::write_partition(out, p);
    out.commit();
    ctx.log.result("partition: " + std::to_string(m.nodes.rows()) + " nodes, " + std::to_string(m.tets.rows()) +
                   " tets into " + std::to_string(parts) + " slabs x " + std::to_string(layers) + " ghost layers (" +
                   std::to_string(timer.seconds()) + " s)");
    for (int r = 0; r < parts; ++r) {
      const auto& rp = p.ranks[static_cast<std::size_t>(r)];
      char line[200];
      std::snprintf(line, sizeof line, "  rank %d: %d owned, %d ghosts, %zu tets, %zu neighbours", r, rp.n_owned(),
                    rp.n_local() - rp.n_owned(), rp.tet_global.size(), rp.neighbours.size());
      ctx.log.result(line);
    }
  });
}
