#pragma once
// Plots of the programs: a Python script of pipelines/ run on a product (history.h5, flow.h5)
// once the run is complete. The numerics in libdel never plot; the programs do, here.
//
// The script is found by name in, first to last:
//   1. $DEL_PIPELINES_DIR (a folder holding the scripts),
//   2. <program dir>/../share/del-flutter/pipelines (an installed tree),
//   3. the source tree's pipelines/ (DEL_SOURCE_PIPELINES_DIR, set by tools/CMakeLists.txt).
// It runs as /usr/bin/python3 with an argument vector (fork/exec, no shell), so any character
// of a path is passed as it is. A plot that cannot be drawn is a note, never an error: the run
// it shows is complete without it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "libdel/core/log.hpp"

namespace del::cli {

/// The path of pipelines script `name` (e.g. "plot_response.py"), or nothing.
[[nodiscard]] std::optional<std::filesystem::path> find_pipeline_script(const std::string& name);

/// Runs `script args...` with the Python interpreter and waits for it. Its output goes to stderr
/// (nowhere when the log is quiet). Returns whether it ran and exited 0; on failure a note says
/// what did not get drawn.
bool run_pipeline_script(const std::filesystem::path& script, const std::vector<std::string>& args, const Log& log);

/// find + run: draws `png` from `input` with the script `name` (`name input -o png`). A missing
/// script or a failing one is a note naming `input` (complete without the plot).
bool plot(const std::string& name, const std::string& input, const std::string& png, const Log& log);

}  // namespace del::cli
