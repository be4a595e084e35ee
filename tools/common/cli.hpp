#pragma once
// The one command-line frame every program shares (options by CLI11, --config TOML file,
// --version, --quiet, exit statuses of docs/architecture.md, one-line errors naming the fault).
// A program declares its options on `app()`, then hands its body to `run()`.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "libdel/core/log.hpp"
#include "libdel/io/product.hpp"

namespace del::cli {

/// What the body of a program receives once the command line is parsed.
struct Context {
  const Log& log;
  io::Provenance provenance;  ///< program, command line and resolved options, for OutputFile
};

class Tool {
 public:
  /// `description`: what the program does; `examples`: lines shown at the end of --help.
  Tool(std::string name, const std::string& description, const std::string& examples);
  CLI::App& app() { return app_; }
  /// Notes and results off whatever the command line says (the ranks other than 0 of a parallel
  /// run, whose output rank 0 prints); errors still print.
  void quiet_always() { quiet_always_ = true; }
  /// Parses argv, runs `body`, maps errors to exit statuses; returns the status for main().
  int run(int argc, char** argv, const std::function<void(const Context&)>& body);

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool quiet_always_ = false;
};

/// The exit-status paragraph every --help shows.
std::string exit_status_help();

}  // namespace del::cli
