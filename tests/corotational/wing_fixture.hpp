#pragma once
// A minimal wing.h5 (del.wing/1: /structure, /material, /planform root_chord) for a plate mesh,
// so the structure-only run can be tested without wingmesh; and its modes.h5 by run_modes.
#include <filesystem>
#include <string>

#include "libdel/io/product.hpp"
#include "libdel/structure/modes_file.hpp"
#include "tests/structure/plate_cases.hpp"
#include "tests/support/temp_dir.hpp"

namespace del::corotational::testing {

inline void write_wing(const std::string& path, const structure::PlateMesh& mesh, const structure::PlateMaterial& m,
                       double root_chord) {
  io::Provenance prov{"test", "test", ""};
  io::OutputFile out(path, del::io::schema::wing, prov);
  out.root().set_attr("model", std::string("test plate"));
  const auto pl = out.root().create_group("planform");
  pl.set_attr("root_chord", root_chord);
  const auto mat = out.root().create_group("material");
  mat.set_attr("youngs_modulus", m.youngs_modulus);
  mat.set_attr("poisson_ratio", m.poisson_ratio);
  mat.set_attr("density", m.density);
  mat.set_attr("thickness", m.thickness);
  const auto st = out.root().create_group("structure");
  const auto n = static_cast<std::uint64_t>(mesh.n_nodes()), t = static_cast<std::uint64_t>(mesh.n_tris());
  st.write("nodes", std::vector<double>(mesh.nodes.data(), mesh.nodes.data() + 3 * n), {n, 3});
  st.write("tris", std::vector<std::int32_t>(mesh.tris.data(), mesh.tris.data() + 3 * t), {t, 3});
  st.write("clamped", mesh.clamped, {n});
  out.commit();
}

inline void write_modes(const std::string& wing, const std::string& modes, int count) {
  structure::ModesOptions o;
  o.wing = wing;
  o.output = modes;
  o.count = count;
  (void)structure::run_modes(o, io::Provenance{"test", "test", ""}, Log("test", true));
}

/// A temporary folder with wing.h5 (an FX-35 plate of n_chord x n_span, aluminium 4 mm), its
/// modes.h5 (n_modes), and other.h5: the same plate in a wing.h5 of another uuid (for lineage
/// checks). Removed with the object.
struct WingFiles {
  test::TempDir scratch;
  std::filesystem::path dir;
  std::string wing, modes, other;
  WingFiles(const std::string& tag, int n_chord, int n_span, int n_modes) : scratch(tag), dir(scratch.path()) {
    const auto mesh = structure::testing::wing(structure::testing::fx35, n_chord, n_span);
    const auto m = structure::testing::aluminium(0.004);
    wing = (dir / "wing.h5").string();
    modes = (dir / "modes.h5").string();
    other = (dir / "other.h5").string();
    write_wing(wing, mesh, m, 1.0);
    write_wing(other, mesh, m, 1.0);
    write_modes(wing, modes, n_modes);
  }
  WingFiles(const WingFiles&) = delete;
  WingFiles& operator=(const WingFiles&) = delete;
};

}  // namespace del::corotational::testing
