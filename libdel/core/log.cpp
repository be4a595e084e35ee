#include "libdel/core/log.hpp"

#include <cmath>
#include <iostream>

#include <unistd.h>

namespace del {

void Log::note(const std::string& text) const {
  if (!quiet_) std::cerr << program_ << ": " << text << '\n';
}

void Log::result(const std::string& text) const { std::cout << text << '\n'; }

void Log::error(const std::string& text) const { std::cerr << program_ << ": error: " << text << std::endl; }

Progress::Progress(const Log& log, std::string what, double total, double start, double interval_s, double log_percent)
    : log_(log),
      what_(std::move(what)),
      total_(total),
      start_(start),
      interval_s_(interval_s),
      log_percent_(log_percent),
      terminal_(isatty(STDERR_FILENO) == 1),
      t0_(std::chrono::steady_clock::now()),
      last_(t0_) {
  const double p0 = total_ > 0 ? 100.0 * start_ / total_ : 0.0;
  next_mark_ = (std::floor(p0 / log_percent_) + 1) * log_percent_;
}

Progress::~Progress() {
  // A run that throws leaves its live line open: end it so the error starts on a line of its own.
  if (open_line_) std::cerr << '\n' << std::flush;
}

std::string Progress::line(double done, const std::string& detail) const {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const double rate = done > start_ && elapsed > 0 ? (done - start_) / elapsed : 0.0;
  char buf[160];
  if (finished_) {
    std::snprintf(buf, sizeof buf, "%s: done in %.1f s", what_.c_str(), elapsed);
  } else {
    const double pct = total_ > 0 ? 100.0 * done / total_ : 0.0;
    const double left = rate > 0 ? (total_ - done) / rate : -1.0;
    char eta[48];
    if (left < 0)
      std::snprintf(eta, sizeof eta, "time left unknown");
    else if (left < 120)
      std::snprintf(eta, sizeof eta, "%.0f s left", left);
    else if (left < 7200)
      std::snprintf(eta, sizeof eta, "%.1f min left", left / 60);
    else
      std::snprintf(eta, sizeof eta, "%.1f h left", left / 3600);
    std::snprintf(buf, sizeof buf, "%s: %5.1f %%, %s", what_.c_str(), pct, eta);
  }
  return detail.empty() ? std::string(buf) : std::string(buf) + "; " + detail;
}

void Progress::write(const std::string& text, bool final) {
  if (terminal_) {
    // Carriage return and erase to the end of the line: the line rewrites itself.
    std::cerr << '\r' << log_.program() << ": " << text << "\033[K";
    if (final) std::cerr << '\n';
    std::cerr << std::flush;
    open_line_ = !final;
  } else {
    log_.note(text);
  }
  printed_ = true;
}

bool Progress::due(double done) const {
  if (log_.quiet() || finished_) return false;
  if (terminal_)
    return !printed_ || std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= interval_s_;
  const double pct = total_ > 0 ? 100.0 * done / total_ : 0.0;
  return pct >= next_mark_ && pct < 100.0;  // the end is finish()'s line
}

void Progress::update(double done, const std::string& detail) {
  if (!due(done)) return;
  if (!terminal_) {
    const double pct = total_ > 0 ? 100.0 * done / total_ : 0.0;
    next_mark_ = (std::floor(pct / log_percent_) + 1) * log_percent_;
  }
  last_ = std::chrono::steady_clock::now();
  write(line(done, detail), false);
}

void Progress::finish(const std::string& detail) {
  if (log_.quiet() || finished_) return;
  finished_ = true;
  if (printed_) write(line(total_, detail), true);
}

}  // namespace del
