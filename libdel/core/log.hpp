#pragma once
// Logging and progress. Results go to stdout, progress and notes to stderr (silenced by --quiet).
// A Log is an object handed to the code that reports, never a global.
#include <chrono>
#include <cstdio>
#include <string>

namespace del {

class Log {
 public:
  explicit Log(std::string program, bool quiet = false) : program_(std::move(program)), quiet_(quiet) {}

  /// A note on stderr, prefixed with the program name; dropped when quiet.
  void note(const std::string& text) const;
  /// A result line on stdout (always printed: it is the program's answer).
  void result(const std::string& text) const;
  /// The one-line error message on stderr (always printed).
  void error(const std::string& text) const;

  [[nodiscard]] bool quiet() const { return quiet_; }
  [[nodiscard]] const std::string& program() const { return program_; }

 private:
  std::string program_;
  bool quiet_;
};

/// Progress of a long loop on stderr: percent, time left and the caller's detail (e.g. "1.7 of 4
/// cycles, tip 0.012 c"). On a terminal one line that rewrites itself (at most every `interval`
/// seconds); elsewhere (a log file, CI, a batch job) a plain line each time another `log_percent`
/// of the work is done, so a log stays short whatever the length of the run. Nothing when quiet.
/// The work is counted in any unit (steps, simulated seconds); `start` is the part done before
/// this run (a resumed run), left out of the rate.
class Progress {
 public:
  Progress(const Log& log, std::string what, double total, double start = 0, double interval_s = 1.0,
           double log_percent = 5.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(double done, const std::string& detail = "");
  /// Whether update(done) would print now: a caller whose detail costs something to build
  /// (every step of a run) asks first.
  [[nodiscard]] bool due(double done) const;
  /// Ends the line (on a terminal) or writes the last one, with the total time.
  void finish(const std::string& detail = "");

 private:
  [[nodiscard]] std::string line(double done, const std::string& detail) const;
  void write(const std::string& text, bool final);

  const Log& log_;
  std::string what_;
  double total_, start_, interval_s_, log_percent_;
  bool terminal_;
  std::chrono::steady_clock::time_point t0_, last_;
  double next_mark_;  ///< percent at which the next plain line is written
  bool printed_ = false, open_line_ = false, finished_ = false;
};

/// Wall-clock stopwatch.
class Timer {
 public:
  Timer() : start_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void reset() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace del
