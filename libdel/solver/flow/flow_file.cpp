#include "libdel/solver/flow/flow_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "libdel/core/error.hpp"
#include "libdel/fluid/surface_loads.hpp"

namespace del::flowrun {
namespace {

/// The wing surface: faces of the moving-wall kind, their unique nodes (ascending) and the
/// faces in local numbering.
struct Surface {
  std::vector<std::int32_t> node, tri_local;
};

Surface wing_surface(const FlowMesh& m) {
  Surface s;
  std::map<Index, std::int32_t> local;
  std::vector<Index> faces;
  for (Index f = 0; f < static_cast<Index>(m.faces.tri.rows()); ++f)
    if (m.faces.kind_of.at(m.faces.tag[static_cast<std::size_t>(f)]) == fluid::BoundaryKind::moving_wall) {
      faces.push_back(f);
      for (int j = 0; j < 3; ++j) local.emplace(m.faces.tri(f, j), 0);
    }
  for (auto& [node, idx] : local) {
    idx = static_cast<std::int32_t>(s.node.size());
    s.node.push_back(node);
  }
  for (const Index f : faces)
    for (int j = 0; j < 3; ++j) s.tri_local.push_back(local.at(m.faces.tri(f, j)));
  return s;
}

void write_xdmf(const std::string& xdmf, const std::string& h5_name, Index n, Index t, std::size_t s, std::size_t f,
                bool has_residual) {
  std::ofstream o(xdmf);
  DEL_REQUIRE(o, "cannot write " << xdmf);
  auto item = [&](const std::string& path, const std::string& dims, const char* type, int prec) {
    o << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << prec
      << "\" Format=\"HDF\">" << h5_name << ":" << path << "</DataItem>\n";
  };
  const std::string nn = std::to_string(n);
  o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"flow\" GridType=\"Uniform\">\n"
    << "      <Topology TopologyType=\"Tetrahedron\" NumberOfElements=\"" << t << "\">\n";
  item("/mesh/tets", std::to_string(t) + " 4", "Int", 4);
  o << "      </Topology>\n      <Geometry GeometryType=\"XYZ\">\n";
  item("/mesh/nodes", nn + " 3", "Float", 8);
  o << "      </Geometry>\n";
  for (const char* name : {"density", "pressure", "mach", "residual_rho"}) {
    if (std::string(name) == "residual_rho" && !has_residual) continue;
    o << "      <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item(std::string("/flow/") + name, nn, "Float", 8);
    o << "      </Attribute>\n";
  }
  o << "      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
  item("/flow/velocity", nn + " 3", "Float", 8);
  o << "      </Attribute>\n    </Grid>\n";
  if (f > 0) {
    o << "    <Grid Name=\"wing\" GridType=\"Uniform\">\n"
      << "      <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << f << "\">\n";
    item("/surface/tris", std::to_string(f) + " 3", "Int", 4);
    o << "      </Topology>\n      <Geometry GeometryType=\"XYZ\">\n";
    item("/surface/x", std::to_string(s) + " 3", "Float", 8);
    o << "      </Geometry>\n      <Attribute Name=\"cp\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item("/surface/cp", std::to_string(s), "Float", 8);
    o << "      </Attribute>\n    </Grid>\n";
  }
  o << "  </Domain>\n</Xdmf>\n";
  DEL_CHECK(o.good(), "writing " << xdmf << " failed");
}

}  // namespace

Coefficients wing_coefficients(const fluid::FlowSolver& s, const fluid::State& w, const FlowConditions& c,
                               const Reference& ref) {
  return wing_coefficients(s.topology(), s.positions(), w, c, ref, s.reduction());
}

Coefficients wing_coefficients(const fluid::EdgeTopology& topo, const Points3& x, const fluid::State& w,
                               const FlowConditions& c, const Reference& ref, const par::Reduction& reduce) {
  const auto load = fluid::pressure_load(topo, x, w, c.gamma, fluid::BoundaryKind::moving_wall, c.pressure(),
                                         ref.moment_point, reduce);
  const double a = c.alpha_deg * M_PI / 180.0, qs = c.dynamic_pressure() * ref.area;
  Coefficients k;
  k.cl = (-std::sin(a) * load.force.x() + std::cos(a) * load.force.z()) / qs;
  k.cd = (std::cos(a) * load.force.x() + std::sin(a) * load.force.z()) / qs;
  k.cm = load.moment.y() / (qs * ref.chord);
  return k;
}

void write_flow_file(const std::string& path, const io::Provenance& prov, const io::InputFile& mesh,
                     const io::InputFile* wing, const FlowMesh& m, const fluid::State& w, const FlowConditions& c,
                     const Reference& ref, const RunPoint& at, const Coefficients& coef,
                     std::span<const double> residual_rho) {
  io::Provenance p = prov;
  p.config = prov.config + "\n# resolved flow conditions\n" + c.to_toml();
  io::OutputFile out(path, io::schema::flow, p);
  out.add_input("mesh", mesh);
  if (wing) out.add_input("wing", *wing);
  const auto& r = out.root();
  r.set_attr("mode", std::string(c.steady ? "steady" : "time-accurate"));
  r.set_attr("status", at.status);
  r.set_attr("time", at.time);
  r.set_attr("step", static_cast<std::int64_t>(at.step));
  r.set_attr("residual", at.residual);
  r.set_attr("residual_first", at.residual_first);
  r.set_attr("history_rows", static_cast<std::int64_t>(at.history_rows));
  r.set_attr("gamma", c.gamma);
  r.set_attr("mach", c.mach);
  r.set_attr("alpha_deg", c.alpha_deg);
  r.set_attr("density", c.density);
  r.set_attr("speed_of_sound", c.speed_of_sound);
  r.set_attr("pressure", c.pressure());
  r.set_attr("dynamic_pressure", c.dynamic_pressure());
  r.set_attr("ref_area", ref.area);
  r.set_attr("ref_chord", ref.chord);
  r.set_attr("moment_ref", std::vector<double>{ref.moment_point.x(), ref.moment_point.y(), ref.moment_point.z()});
  r.set_attr("CL", coef.cl);
  r.set_attr("CD", coef.cd);
  r.set_attr("CM", coef.cm);

  const auto n = static_cast<std::uint64_t>(w.cols());
  const auto nt = static_cast<std::uint64_t>(m.tets.rows());
  const auto mg = r.create_group("mesh");
  mg.write<double>("nodes", std::span<const double>(m.x.data(), n * 3), {n, 3});
  mg.write<std::int32_t>("tets", std::span<const std::int32_t>(m.tets.data(), nt * 4), {nt, 4});

  // W is stored node-major (n x 5), exactly the solver's column-per-node memory layout.
  const auto fg = r.create_group("flow");
  fg.write<double>("W", std::span<const double>(w.data(), n * 5), {n, 5});
  std::vector<double> rho(n), pres(n), mach(n), vel(n * 3);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double* wi = w.data() + 5 * i;
    rho[i] = wi[0];
    pres[i] = fluid::pressure(wi, c.gamma);
    double v2 = 0;
    for (int k = 0; k < 3; ++k) {
      vel[3 * i + k] = wi[1 + k] / wi[0];
      v2 += vel[3 * i + k] * vel[3 * i + k];
    }
    mach[i] = std::sqrt(v2 / (c.gamma * std::max(pres[i], 0.0) / rho[i]));
  }
  fg.write("density", rho);
  fg.write("pressure", pres);
  fg.write("mach", mach);
  fg.write("velocity", vel, {n, 3});
  if (residual_rho.size() == n) fg.write<double>("residual_rho", residual_rho, {n});

  const Surface s = wing_surface(m);
  const auto ns = s.node.size(), nf = s.tri_local.size() / 3;
  const auto sg = r.create_group("surface");
  std::vector<double> xs(ns * 3), cp(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    for (int k = 0; k < 3; ++k) xs[3 * i + k] = m.x(s.node[i], k);
    cp[i] = (pres[static_cast<std::size_t>(s.node[i])] - c.pressure()) / c.dynamic_pressure();
  }
  sg.write("nodes", s.node);
  sg.write("tris", s.tri_local, {nf, 3});
  sg.write("x", xs, {ns, 3});
  sg.write("cp", cp);
  out.commit();

  const std::filesystem::path h5(path);
  write_xdmf(std::filesystem::path(h5).replace_extension(".xdmf").string(), h5.filename().string(),
             static_cast<Index>(n), static_cast<Index>(nt), ns, nf, residual_rho.size() == n);
}

RestartState read_restart(const std::string& path, const io::InputFile& mesh, Index n_nodes) {
  const io::InputFile in(path, io::schema::flow);
  in.require_made_from("mesh", mesh);
  const auto& r = in.root();
  RestartState s;
  const auto n = static_cast<std::uint64_t>(n_nodes);
  const auto w = r.read<double>("flow/W", {n, 5});
  s.w = Eigen::Map<const fluid::State>(w.data(), 5, n_nodes);
  s.mode = r.attr_string("mode");
  s.at.status = r.attr_string("status");
  s.at.time = r.attr_double("time");
  s.at.step = r.attr_int("step");
  s.at.residual = r.attr_double("residual");
  s.at.residual_first = r.attr_double("residual_first");
  s.at.history_rows = r.attr_int("history_rows");
  return s;
}

}  // namespace del::flowrun
