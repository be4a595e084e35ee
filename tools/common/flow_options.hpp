#pragma once
// The command line of the flow run (libdel/solver/flow/flow_run_options.hpp), shared by every
// program that runs a flow: delrun (flow and coupled runs) and the test driver flowrun_cli.
#include <CLI/CLI.hpp>

#include "libdel/solver/flow/flow_run_options.hpp"

namespace del::cli {

/// Declares every flow-run option on `app` (named options only; the program owns its
/// positional inputs and -o). A program with other run modes that share the meaning of
/// --duration and --dt declares those itself and passes `with_time_options = false`.
void add_flow_options(CLI::App& app, flowrun::FlowRunOptions& o, bool with_time_options = true);

}  // namespace del::cli
