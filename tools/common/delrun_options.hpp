#pragma once
// delrun's command line (tools/delrun.cpp): every option bound straight into the run's options
// (libdel/solver/delrun/delrun.hpp). An option that several modes share with one meaning
// (--duration, --dt, --cycles, --state-every) is written into each mode's struct at once, so no
// mode's values are copied from another's and each keeps its own default.
#include <CLI/CLI.hpp>

#include "libdel/solver/delrun/delrun.hpp"

namespace del::cli {

/// The run's options and what only the program does with them (the plots).
struct DelrunCommandLine {
  delrun::DelrunOptions run;
  bool no_plot = false;  ///< coupled run: no response.png
  bool plot = false;     ///< structure-only run: response.png
};

void add_delrun_options(CLI::App& app, DelrunCommandLine& options);

}  // namespace del::cli
