#include "tools/common/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>

extern char** environ;

namespace del::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* python = "/usr/bin/python3";

std::optional<fs::path> script_in(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  const fs::path p = dir / name;
  if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec);
  return std::nullopt;
}

// posix_spawn file actions, released however the spawn ends.
class FileActions {
 public:
  FileActions() { posix_spawn_file_actions_init(&a_); }
  ~FileActions() { posix_spawn_file_actions_destroy(&a_); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &a_; }

 private:
  posix_spawn_file_actions_t a_;
};

}  // namespace

std::optional<fs::path> find_pipeline_script(const std::string& name) {
  if (const char* dir = std::getenv("DEL_PIPELINES_DIR"); dir && *dir)
    if (auto p = script_in(dir, name)) return p;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    if (auto p = script_in(exe.parent_path() / ".." / "share" / "del-flutter" / "pipelines", name)) return p;
#ifdef DEL_SOURCE_PIPELINES_DIR
  if (auto p = script_in(DEL_SOURCE_PIPELINES_DIR, name)) return p;
#endif
  return std::nullopt;
}

bool run_pipeline_script(const fs::path& script, const std::vector<std::string>& args, const Log& log) {
  std::vector<std::string> words = {python, script.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  FileActions actions;
  // The script's stdout is not the program's answer: it goes where the notes go.
  if (log.quiet()) {
    posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_adddup2(actions.get(), STDERR_FILENO, STDOUT_FILENO);
  }
  pid_t pid = 0;
  const int err = posix_spawn(&pid, python, actions.get(), nullptr, argv.data(), environ);
  if (err != 0) {
    log.note(std::string("cannot run ") + python + ": " + std::strerror(err));
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool plot(const std::string& name, const std::string& input, const std::string& png, const Log& log) {
  const auto script = find_pipeline_script(name);
  if (!script) {
    log.note("pipelines/" + name + " not found (set DEL_PIPELINES_DIR); no " + fs::path(png).filename().string() +
             " (the run itself is complete: " + input + ")");
    return false;
  }
  if (run_pipeline_script(*script, {input, "-o", png}, log)) return true;
  log.note(name + " failed; no " + fs::path(png).filename().string() + " (the run itself is complete: " + input + ")");
  return false;
}

}  // namespace del::cli
