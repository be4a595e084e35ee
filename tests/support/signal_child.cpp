// The child of the run_program tests: ends the way its argument says, so the tests can check
// what run_program reports for each ending.
//   signal_child exit <n>      exits with code n (after a line on stdout and one on stderr)
//   signal_child segv|kill     kills itself with SIGSEGV / SIGKILL (after a line on stderr)
//   signal_child sleep         sleeps until a signal ends it
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const char* how = argv[1];
  if (std::strcmp(how, "exit") == 0 && argc == 3) {
    std::puts("to stdout");
    std::fflush(stdout);  // the order on a shared file is the order written
    std::fputs("to stderr\n", stderr);
    return std::atoi(argv[2]);
  }
  std::fputs("about to die\n", stderr);
  std::fflush(nullptr);
  if (std::strcmp(how, "segv") == 0) {
    std::signal(SIGSEGV, SIG_DFL);  // a sanitizer's handler would turn the signal into an exit
    std::raise(SIGSEGV);
  } else if (std::strcmp(how, "kill") == 0) {
    std::raise(SIGKILL);
  } else if (std::strcmp(how, "sleep") == 0) {
    for (;;) ::pause();
  }
  return 2;
}
