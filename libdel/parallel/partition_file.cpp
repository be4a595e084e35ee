#include "libdel/parallel/partition_file.hpp"

#include "libdel/core/error.hpp"

namespace del::par {
namespace {
using h5::Dims;

std::vector<std::int32_t> i32(const std::vector<Index>& v) { return {v.begin(), v.end()}; }
std::vector<Index> idx(const std::vector<std::int32_t>& v) { return {v.begin(), v.end()}; }

}  // namespace

void write_partition(const io::OutputFile& out, const Partition& p) {
  const auto& r = out.root();
  r.set_attr("n_parts", static_cast<std::int64_t>(p.n_parts));
  r.set_attr("ghost_layers", static_cast<std::int64_t>(p.ghost_layers));
  r.write("owner", p.owner);
  r.write("cuts", p.cuts);
  for (int k = 0; k < p.n_parts; ++k) {
    const auto& part = p.ranks[static_cast<std::size_t>(k)];
    const auto g = r.create_group("rank_" + std::to_string(k));
    g.set_attr("n_owned", static_cast<std::int64_t>(part.n_owned()));
    g.write("local_to_global", i32(part.local_to_global));
    g.write("layer_offsets", i32(part.layer_offsets));
    g.write("tets", i32(part.tets), Dims{part.tets.size() / 4, 4});
    g.write("tet_global", i32(part.tet_global));
    g.write("neighbours", std::vector<std::int32_t>(part.neighbours.begin(), part.neighbours.end()));
    g.write("recv_ptr", i32(part.recv_ptr));
    g.write("recv", i32(part.recv));
    g.write("send_ptr", i32(part.send_ptr));
    g.write("send", i32(part.send));
  }
}

Partition read_partition(const io::InputFile& in, const io::InputFile* mesh, int n_ranks) {
  const auto& r = in.root();
  Partition p;
  p.n_parts = static_cast<int>(r.attr_int("n_parts"));
  p.ghost_layers = static_cast<int>(r.attr_int("ghost_layers"));
  const std::string redo =
      "rerun: partition " + (mesh ? mesh->path() : std::string("MESH")) + " --parts " +
      std::to_string(n_ranks > 0 ? n_ranks : p.n_parts) + " --ghost-layers " + std::to_string(p.ghost_layers) +
      " -o part-" + std::to_string(n_ranks > 0 ? n_ranks : p.n_parts) + "x" + std::to_string(p.ghost_layers) + ".h5";
  if (mesh) {
    const std::string u = in.input_uuid("mesh");
    DEL_REQUIRE(u == mesh->uuid(), in.path()
                                       << " was made from mesh " << (u.empty() ? "(none recorded)" : u) << ", not from "
                                       << mesh->path() << " (uuid " << mesh->uuid() << "); " << redo);
  }
  DEL_REQUIRE(n_ranks <= 0 || n_ranks == p.n_parts,
              in.path() << " has " << p.n_parts << " parts but the run has " << n_ranks << " ranks; " << redo);
  p.owner = r.read<std::int32_t>("owner", {0});
  p.cuts = r.read<double>("cuts", {static_cast<std::uint64_t>(std::max(0, p.n_parts - 1))});
  for (int k = 0; k < p.n_parts; ++k) {
    const auto g = r.open_group("rank_" + std::to_string(k));
    RankPart part;
    part.local_to_global = idx(g.read<std::int32_t>("local_to_global", {0}));
    part.layer_offsets = idx(g.read<std::int32_t>("layer_offsets", {static_cast<std::uint64_t>(p.ghost_layers) + 2}));
    part.tets = idx(g.read<std::int32_t>("tets", {0, 4}));
    part.tet_global = idx(g.read<std::int32_t>("tet_global", {part.tets.size() / 4}));
    const auto nb = g.read<std::int32_t>("neighbours", {0});
    part.neighbours.assign(nb.begin(), nb.end());
    part.recv_ptr = idx(g.read<std::int32_t>("recv_ptr", {nb.size() + 1}));
    part.recv = idx(g.read<std::int32_t>("recv", {0}));
    part.send_ptr = idx(g.read<std::int32_t>("send_ptr", {nb.size() + 1}));
    part.send = idx(g.read<std::int32_t>("send", {0}));
    const auto n_local = static_cast<Index>(part.local_to_global.size());
    for (auto v : part.recv)
      DEL_REQUIRE(v >= part.n_owned() && v < n_local, g.where() << "/recv: " << v << " is not a ghost index");
    for (auto v : part.send)
      DEL_REQUIRE(v >= 0 && v < part.n_owned(), g.where() << "/send: " << v << " is not an owned index");
    p.ranks.push_back(std::move(part));
  }
  return p;
}

}  // namespace del::par
