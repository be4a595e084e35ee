#pragma once
// Shared pieces of the flow-run tests: the options of a small run (scratch folders: tests/support).
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"
#include "libdel/solver/flow/flow_run.hpp"
#include "tests/flowrun/channel_mesh.hpp"
#include "tests/support/temp_dir.hpp"

namespace del::flowrun::test {

using ::del::test::TempDir;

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
inline FlowRunOptions channel_run(const TempDir& d, int nx, int nz, double bump_thickness) {
  const ChannelSpec spec{.nx = nx, .nz = nz, .bump_thickness = bump_thickness};
  write_mesh_file(d.file("mesh.h5"), make_channel(spec));
  return base_options(d.file("mesh.h5"), d.file("run"));
}

}  // namespace del::flowrun::test
