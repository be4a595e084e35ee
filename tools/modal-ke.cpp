// modal-ke: kinetic energy of the wing carried by each natural mode over time.
//
// Reads   history.h5 (del.history/1), modes.h5 (del.modes/1), from the same wing.h5
// Writes  modal-ke.h5 (del.modal-ke/1, docs/modal-ke.md)
// Sample runs:
//   modal-ke runs/M0.93-rho0.080/history.h5 modes.h5 -o runs/M0.93-rho0.080/modal-ke.h5
//   modal-ke history.h5 modes.h5 --modes 12 -o modal-ke.h5
#include "libdel/post/post_runs.hpp"
#include "tools/common/cli.hpp"

int main(int argc, char** argv) {
  del::cli::Tool tool("modal-ke",
                      "Projects the sampled structural velocity of a run on the first K mass-normalised natural\n"
                      "modes: eta_dot_k = phi_k^T M q_dot, KE_k = eta_dot_k^2/2 (J), each mode's share of the\n"
                      "total kinetic energy, and the share the K modes miss (a check of the basis).",
                      "  modal-ke history.h5 modes.h5 -o modal-ke.h5\n"
                      "  modal-ke history.h5 modes.h5 --modes 12 -o modal-ke.h5");
  del::post::ModalKeOptions o;
  std::vector<std::string> inputs;
  auto& app = tool.app();
  app.add_option("inputs", inputs, "history.h5 and modes.h5")->required()->expected(2)->check(CLI::ExistingFile);
  app.add_option("-o,--output", o.output, "modal-ke.h5 to write")->required();
  app.add_option("--modes", o.count, "Number of modes K (all in modes.h5 if fewer)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    o.history = inputs.at(0);
    o.modes = inputs.at(1);
    (void)del::post::run_modal_ke(o, ctx.provenance, ctx.log);
  });
}
