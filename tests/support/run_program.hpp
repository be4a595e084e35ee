#pragma once
// Running programs from the tests. A command line is run by /bin/sh as `exec <command>`, so the
// shell applies the command's own redirections and then becomes the program: the status that
// comes back is the program's own, and a program killed by a signal is seen as killed, never as
// an exit code (std::system's WEXITSTATUS of a killed child reads 0). Standard output and
// standard error are captured (into the strings asked for, else dropped).
#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace del::test {

/// How a child process ended: with an exit code, or killed by a signal.
struct ProcessStatus {
  int exit_code = -1;  ///< the exit code when the process exited, else -1
  int signal = 0;      ///< the signal that killed the process, else 0
  [[nodiscard]] bool exited() const { return signal == 0; }
  /// "exit 3", or "killed by SIGSEGV (Segmentation fault)".
  [[nodiscard]] std::string describe() const;
};

/// The status waitpid reported, decoded.
ProcessStatus decode_wait_status(int status);
/// "SIGSEGV", "SIGKILL", ... ("signal N" for a number without a name).
std::string signal_name(int signal);

/// Thrown by run_program when the program was killed by a signal; the message names the command
/// and the signal and ends with the program's last standard-error output. A test that gets it
/// fails (Boost.Test reports the exception), whatever the test expected of the exit code.
class KilledBySignal : public std::runtime_error {
 public:
  KilledBySignal(const std::string& command, const ProcessStatus& status, const std::string& err);
  [[nodiscard]] int signal() const { return signal_; }

 private:
  int signal_;
};

/// Runs `command` and waits for it; stdout and stderr go into *out and *err when given. Never
/// fails by itself: for the tests that expect a signal.
ProcessStatus run_process(const std::string& command, std::string* err = nullptr, std::string* out = nullptr);

/// Runs `command` (logged as "$ command" at message level) and returns its exit code; throws
/// KilledBySignal when a signal killed it.
int run_program(const std::string& command, std::string* err = nullptr, std::string* out = nullptr);

/// What run_program gives, in one value: exit code and both outputs.
struct ProgramRun {
  int status = -1;
  std::string out, err;
};
ProgramRun capture_program(const std::string& command);

/// A program running in the background (the tests that stop it with a signal): started like
/// run_process, its output left where the command line sends it. The destructor kills
/// (SIGKILL) and reaps a child that is still running, so none outlives its test.
class ChildProcess {
 public:
  explicit ChildProcess(const std::string& command);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Sends `signal` to the child (nothing once it has been waited for).
  void send(int signal) const;
  /// Waits for the child to end; a second call returns the same status.
  ProcessStatus wait();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  ProcessStatus status_;
};

}  // namespace del::test
