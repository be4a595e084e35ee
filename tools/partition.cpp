// partition: spanwise slabs of a tetrahedral mesh, with ghost layers, for MPI runs of delrun.
//
// Reads   mesh.h5 (del.mesh/1)
// Writes  part-<N>x<L>.h5 (del.partition/1, docs/partition.md), reused by every run on that mesh
// Sample runs:
//   partition mesh.h5 --parts 4 --ghost-layers 1 -o part-4x1.h5
//   partition mesh.h5 --parts 2 --ghost-layers 4 -o part-2x4.h5
#include <cstdio>

#include "libdel/io/product.hpp"
#include "libdel/mesh/advfront/mesh_reader.hpp"
#include "libdel/parallel/partition_file.hpp"
#include "tools/common/cli.hpp"

int main(int argc, char** argv) {
  del::cli::Tool tool("partition",
                      "Cuts the mesh into N spanwise slabs (planes y = const, equal node counts) and gives each\n"
                      "rank L layers of ghost nodes copied from its neighbours, with local numbering (owned\n"
                      "nodes first, then ghost layers), local-to-global maps and send/receive lists. With L = 1\n"
                      "ghosts are refreshed before every use of neighbour data; with L = 4 once per stage.",
                      "  partition mesh.h5 --parts 4 --ghost-layers 1 -o part-4x1.h5\n"
                      "  partition mesh.h5 --parts 2 --ghost-layers 4 -o part-2x4.h5");
  std::string mesh_path, out_path;
  int parts = 1, layers = 1;
  auto& app = tool.app();
  app.add_option("mesh", mesh_path, "mesh.h5 (del.mesh/1)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output", out_path, "Partition file to write (part-<N>x<L>.h5 by convention)")->required();
  app.add_option("--parts", parts, "Number of slabs N = MPI ranks of the runs")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_option("--ghost-layers", layers, "Ghost layers L (1 to 4)")->capture_default_str()->check(CLI::Range(1, 4));
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    const del::io::InputFile mesh(mesh_path, del::io::schema::mesh);
    const auto m = del::advfront::read_mesh(mesh, del::advfront::MeshParts::volume);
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
