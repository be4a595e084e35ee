#include "libdel/solver/coupled/snapshots.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/io/h5.hpp"
#include "libdel/io/product.hpp"

namespace del::coupled {
namespace {

namespace fs = std::filesystem;

std::string snapshot_name(long i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "flow-%06ld.h5", i);
  return buf;
}

}  // namespace

SnapshotWriter::SnapshotWriter(SnapshotContext c) : c_(std::move(c)) {
  const fs::path dir = fs::path(c_.run_dir) / "snapshots";
  fs::create_directories(dir);
  const std::string topo = (dir / "topology.h5").string();
  // Written under a temporary name and renamed, like every product, so a half-written file is never seen.
  const std::string tmp = topo + ".tmp";
  {
    auto f = h5::File::create(tmp);
    f.root().write<std::int32_t>(
        "tets", std::span<const std::int32_t>(c_.tets.data(), static_cast<std::size_t>(c_.tets.size())),
        {static_cast<std::uint64_t>(c_.tets.rows()), 4});
    f.root().write<std::int32_t>(
        "wing_tris", std::span<const std::int32_t>(c_.wing_tris.data(), static_cast<std::size_t>(c_.wing_tris.size())),
        {static_cast<std::uint64_t>(c_.wing_tris.rows()), 3});
    f.close();
  }
  fs::rename(tmp, topo);
}

void SnapshotWriter::resume(long count, std::vector<double> times) {
  DEL_CHECK(static_cast<long>(times.size()) == count, "snapshot resume: " << times.size() << " times for " << count);
  times_ = std::move(times);
}

void SnapshotWriter::write(double t, const Points3& x, const fluid::State& w) {
  const Index n = w.cols();
  std::vector<double> rho(static_cast<std::size_t>(n)), p(rho.size()), mach(rho.size()), vel(3 * rho.size());
  for (Index i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    rho[u] = w(0, i);
    double v2 = 0;
    for (int d = 0; d < 3; ++d) {
      vel[3 * u + static_cast<std::size_t>(d)] = w(1 + d, i) / w(0, i);
      v2 += vel[3 * u + static_cast<std::size_t>(d)] * vel[3 * u + static_cast<std::size_t>(d)];
    }
    p[u] = (c_.gamma - 1.0) * (w(4, i) - 0.5 * rho[u] * v2);
    mach[u] = std::sqrt(v2 / std::max(c_.gamma * p[u] / rho[u], 1e-300));
  }
  const Index ns = c_.n_surface;
  std::vector<double> cp(static_cast<std::size_t>(ns));
  for (Index i = 0; i < ns; ++i)
    cp[static_cast<std::size_t>(i)] = (p[static_cast<std::size_t>(i)] - c_.p_inf) / c_.q_inf;

  const fs::path dir = fs::path(c_.run_dir) / "snapshots";
  const std::string path = (dir / snapshot_name(count())).string(), tmp = path + ".tmp";
  {
    auto f = h5::File::create(tmp);
    const auto& r = f.root();
    r.set_attr("time", t);
    const auto un = static_cast<std::uint64_t>(n);
    r.write<double>("x", std::span<const double>(x.data(), static_cast<std::size_t>(x.size())), {un, 3});
    r.write<double>("wing_x", std::span<const double>(x.data(), static_cast<std::size_t>(3 * ns)),
                    {static_cast<std::uint64_t>(ns), 3});
    r.write<double>("density", rho, {un});
    r.write<double>("pressure", p, {un});
    r.write<double>("mach", mach, {un});
    r.write<double>("velocity", vel, {un, 3});
    r.write<double>("wing_cp", cp, {static_cast<std::uint64_t>(ns)});
    f.close();
  }
  fs::rename(tmp, path);
  times_.push_back(t);
  write_xdmf();
}

void SnapshotWriter::write_xdmf() const {
  const Index n_tets = c_.tets.rows(), n_tris = c_.wing_tris.rows();
  const Index ns = c_.n_surface;
  std::ostringstream o;
  o.precision(17);
  auto item = [&](const std::string& file, const std::string& path, const std::string& dims, const char* type,
                  int prec) {
    o << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << prec
      << "\" Format=\"HDF\">snapshots/" << file << ":" << path << "</DataItem>\n";
  };
  const std::string nn = std::to_string(c_.n_nodes);
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  for (const char* part : {"flow", "wing"}) {
    const bool flow = std::string(part) == "flow";
    o << "    <Grid Name=\"" << part << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t i = 0; i < times_.size(); ++i) {
      const std::string file = snapshot_name(static_cast<long>(i));
      o << "      <Grid Name=\"" << part << "-" << i << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << times_[i] << "\"/>\n";
      if (flow) {
        o << "        <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << n_tets << "\">\n";
        item("topology.h5", "/tets", std::to_string(n_tets) + " 4", "Int", 4);
        o << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
        item(file, "/x", nn + " 3", "Float", 8);
        o << "        </Geometry>\n";
        for (const char* name : {"density", "pressure", "mach"}) {
          o << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
          item(file, std::string("/") + name, nn, "Float", 8);
          o << "        </Attribute>\n";
        }
        o << "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
        item(file, "/velocity", nn + " 3", "Float", 8);
        o << "        </Attribute>\n";
      } else {
        o << "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << n_tris << "\">\n";
        item("topology.h5", "/wing_tris", std::to_string(n_tris) + " 3", "Int", 4);
        o << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
        item(file, "/wing_x", std::to_string(ns) + " 3", "Float", 8);
        o << "        </Geometry>\n        <Attribute Name=\"cp\" AttributeType=\"Scalar\" Center=\"Node\">\n";
        item(file, "/wing_cp", std::to_string(ns), "Float", 8);
        o << "        </Attribute>\n";
      }
      o << "      </Grid>\n";
    }
    o << "    </Grid>\n";
  }
  o << "  </Domain>\n</Xdmf>\n";
  io::write_text_atomically((fs::path(c_.run_dir) / "flow-series.xdmf").string(), o.str());
}

std::vector<double> snapshot_times(const std::string& run_dir, long count) {
  std::vector<double> t;
  for (long i = 0; i < count; ++i) {
    const std::string path = (fs::path(run_dir) / "snapshots" / snapshot_name(i)).string();
    DEL_REQUIRE(fs::exists(path), "resume: snapshot " << path << " of the checkpoint is missing");
    t.push_back(h5::File::open_read(path).root().attr_double("time"));
  }
  return t;
}

}  // namespace del::coupled
