#include "tests/support/run_program.hpp"

#include <boost/test/unit_test.hpp>
#include <signal.h>
#include <string.h>  // sigabbrev_np, strsignal (glibc)
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <memory>
#include <system_error>

namespace del::test {

namespace {

struct CloseFile {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, CloseFile>;

/// An anonymous temporary file (gone when closed) for one output stream of the child.
File capture_file() {
  File f(std::tmpfile());
  if (!f) throw std::system_error(errno, std::generic_category(), "run_program: tmpfile");
  return f;
}

std::string contents(std::FILE* f) {
  std::string text;
  std::rewind(f);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  return text;
}

/// fork + exec of `/bin/sh -c "exec <command>"`; stdout and stderr onto the given descriptors
/// when they are not -1. Returns the child's pid.
pid_t start(const std::string& command, int out_fd, int err_fd) {
  const std::string script = "exec " + command;
  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "run_program: fork");
  if (pid == 0) {
    // In the child only async-signal-safe calls until exec.
    if (out_fd >= 0) ::dup2(out_fd, STDOUT_FILENO);
    if (err_fd >= 0) ::dup2(err_fd, STDERR_FILENO);
    ::execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

ProcessStatus wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "run_program: waitpid");
  return decode_wait_status(status);
}

/// The last lines of a program's error output, for a message.
std::string tail(const std::string& text, std::size_t max_chars = 2000) {
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

}  // namespace

ProcessStatus decode_wait_status(int status) {
  ProcessStatus s;
  if (WIFEXITED(status)) {
    s.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    s.signal = WTERMSIG(status);
  }
  return s;
}

std::string signal_name(int signal) {
  const char* abbrev = ::sigabbrev_np(signal);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

std::string ProcessStatus::describe() const {
  if (exited()) return "exit " + std::to_string(exit_code);
  const char* text = ::strsignal(signal);
  return "killed by " + signal_name(signal) + (text ? std::string(" (") + text + ")" : std::string());
}

KilledBySignal::KilledBySignal(const std::string& command, const ProcessStatus& status, const std::string& err)
    : std::runtime_error("`" + command + "` was " + status.describe() +
                         (err.empty() ? "" : "; its stderr:\n" + tail(err))),
      signal_(status.signal) {}

ProcessStatus run_process(const std::string& command, std::string* err, std::string* out) {
  std::fflush(nullptr);  // nothing buffered in this process is written twice by the child
  const File out_file = capture_file(), err_file = capture_file();
  const ProcessStatus status = wait_for(start(command, ::fileno(out_file.get()), ::fileno(err_file.get())));
  if (out) *out = contents(out_file.get());
  if (err) *err = contents(err_file.get());
  return status;
}

int run_program(const std::string& command, std::string* err, std::string* out) {
  BOOST_TEST_MESSAGE("$ " << command);
  std::string err_text;
  const ProcessStatus status = run_process(command, &err_text, out);
  if (!status.exited()) throw KilledBySignal(command, status, err_text);
  if (err) *err = std::move(err_text);
  return status.exit_code;
}

ProgramRun capture_program(const std::string& command) {
  ProgramRun r;
  r.status = run_program(command, &r.err, &r.out);
  return r;
}

ChildProcess::ChildProcess(const std::string& command) {
  std::fflush(nullptr);
  pid_ = start(command, -1, -1);
}

ChildProcess::~ChildProcess() {
  if (reaped_) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

void ChildProcess::send(int signal) const {
  if (!reaped_) ::kill(pid_, signal);
}

ProcessStatus ChildProcess::wait() {
  if (!reaped_) {
    status_ = wait_for(pid_);
    reaped_ = true;
  }
  return status_;
}

}  // namespace del::test
