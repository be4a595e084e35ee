// The flow-only run as a program, wired as delrun is (add_flow_options + run_flow, then the
// plot): the CLI tests run it to check exit statuses and the run folder end to end.
#include "libdel/core/error.hpp"
#include "libdel/solver/flow/flow_run.hpp"
#include "tools/common/cli.hpp"
#include "tools/common/flow_options.hpp"
#include "tools/common/plot.hpp"

int main(int argc, char** argv) {
  del::cli::Tool tool("flowrun_cli", "Flow-only run of a rigid wing (test driver of libdel/solver/flow).",
                      "  flowrun_cli mesh.h5 --steady --mach 0.5 --density 1.2 --ref-area 1 --ref-chord 1 -o run/");
  del::flowrun::FlowRunOptions fo;
  std::string plot_script;
  std::vector<std::string> inputs;
  tool.app().add_option("inputs", inputs, "mesh.h5 [wing.h5]")->required()->expected(1, 2);
  tool.app().add_option("-o,--output", fo.run_dir, "Run folder")->required();
  tool.app().add_option("--plot-script", plot_script, "pipelines/plot_cp.py (PNG of Cp)");
  del::cli::add_flow_options(tool.app(), fo);
  return tool.run(argc, argv, [&](const del::cli::Context& ctx) {
    fo.mesh = inputs.at(0);
    if (inputs.size() > 1) fo.wing = inputs[1];
    const auto r = del::flowrun::run_flow(fo, ctx.provenance, ctx.log);
    if (!plot_script.empty() &&
        !del::cli::run_pipeline_script(plot_script, {r.flow_file, "-o", fo.run_dir + "/cp.png"}, ctx.log))
      ctx.log.note("plot_cp.py failed; no cp.png (the run itself is complete)");
  });
}
