#pragma once
// Shared pieces of the flow-run tests: a scratch folder and the options of a small run.
#include <filesystem>
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/flow/flow_run.hpp"
#include "tests/flowrun/channel_mesh.hpp"

namespace del::flowrun::test {

struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& name) : dir(std::filesystem::temp_directory_path() / ("del_flowrun_" + name)) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  [[nodiscard]] std::string f(const std::string& name) const { return (dir / name).string(); }
};

inline io::Provenance test_provenance() { return {"test_flowrun", "test_flowrun", ""}; }

/// A time-accurate run at Mach 0.5 in air at sea-level density, referenced to a unit area and chord.
inline FlowRunOptions base_options(const std::string& mesh, const std::string& run_dir) {
  FlowRunOptions o;
  o.mesh = mesh;
  o.run_dir = run_dir;
  o.mach = 0.5;
  o.density = 1.225;
  o.ref_area = 1.0;
  o.ref_chord = 1.0;
  o.max_steps = 10;
  return o;
}

/// The base options of a run in d/run on a bump channel of nx x nz cells (written to d/mesh.h5).
inline FlowRunOptions channel_run(const Scratch& d, int nx, int nz, double bump_thickness) {
  ChannelSpec spec;
  spec.nx = nx;
  spec.nz = nz;
  spec.bump_thickness = bump_thickness;
  write_mesh_file(d.f("mesh.h5"), make_channel(spec));
  return base_options(d.f("mesh.h5"), d.f("run"));
}

}  // namespace del::flowrun::test
