#include "tools/common/cli.hpp"

#include <iostream>
#include <sstream>

#include "libdel/core/error.hpp"
#include "libdel/core/suggest.hpp"
#include "libdel/core/version.hpp"

namespace del::cli {
namespace {

std::string quote(const std::string& s) {
  if (!s.empty() && s.find_first_of(" \t\"'$\\") == std::string::npos) return s;
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<std::string> long_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  return names;
}

}  // namespace

std::string exit_status_help() {
  return "Exit status: 0 success; 1 failure while computing; 2 usage error; 3 bad input (missing or\n"
         "unreadable file, wrong schema, inconsistent lineage, value out of range); 4 stopped on\n"
         "purpose with a valid checkpoint (rerun with --resume).";
}

Tool::Tool(std::string name, const std::string& description, const std::string& examples)
    : name_(std::move(name)), app_(description, name_) {
  app_.set_version_flag("--version", std::string(name_) + " " + del::version + " (git " + del::git_revision + ")");
  app_.add_flag("-q,--quiet", quiet_, "No progress or notes on stderr (results and errors still print)");
  app_.set_config("--config", "",
                  "TOML file of options (keys are the long option names); "
                  "command-line values override it");
  app_.allow_config_extras(CLI::config_extras_mode::error);
  app_.footer("Examples:\n" + examples + "\n" + exit_status_help());
  app_.get_formatter()->column_width(34);
}

int Tool::run(int argc, char** argv, const std::function<void(const Context&)>& body) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app_.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app_.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string hint;
    if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
      const auto names = long_names(app_);
      for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a.rfind("--", 0) != 0) continue;
        a = a.substr(0, a.find('='));
        if (std::find(names.begin(), names.end(), a) == names.end()) hint = did_you_mean(a, names);
        if (!hint.empty()) break;
      }
    } else if (dynamic_cast<const CLI::ConfigError*>(&e)) {
      // An unknown key in the --config file: suggest the nearest option name.
      std::vector<std::string> keys;
      for (const auto& n : long_names(app_)) keys.push_back(n.substr(2));
      std::istringstream is(e.what());
      for (std::string w; is >> w;) {
        if (!did_you_mean(w, keys).empty() && std::find(keys.begin(), keys.end(), w) == keys.end()) {
          hint = did_you_mean(w, keys);
          break;
        }
      }
    }
    std::cerr << name_ << ": error: " << e.what() << hint << "\n"
              << name_ << ": run '" << name_ << " --help' for the options\n";
    return static_cast<int>(Exit::usage);
  }

  std::string cmd;
  for (int i = 0; i < argc; ++i) cmd += (i ? " " : "") + quote(argv[i]);
  const Log log(name_, quiet_ || quiet_always_);
  try {
    body(Context{log, io::Provenance{name_, cmd, app_.config_to_str(true, false)}});
    return 0;
  } catch (const Error& e) {
    log.error(e.what());
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    log.error("out of memory");
    return static_cast<int>(Exit::compute);
  } catch (const std::exception& e) {
    log.error(e.what());
    return static_cast<int>(Exit::compute);
  }
}

}  // namespace del::cli
