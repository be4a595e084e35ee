#pragma once
// A minimal test harness for programs run under mpiexec (Boost.Test does not know about ranks):
// every rank counts its checks, failures are printed with the rank, and `finish` sums the
// counts over ranks, prints "N passed, N failed" on rank 0 and gives the exit status (non-zero
// on every rank when any rank failed, so mpiexec reports the failure).
#include <iostream>
#include <sstream>
#include <string>

#include "libdel/parallel/comm.hpp"

namespace del::test {

class MpiCheck {
 public:
  explicit MpiCheck(const par::Reduction& reduce) : reduce_(reduce) {}

  /// Records one check; prints `what` on failure.
  bool operator()(bool ok, const std::string& what) {
    if (ok) {
      ++passed_;
    } else {
      ++failed_;
      std::ostringstream os;
      os << "rank " << reduce_.rank() << " of " << reduce_.n_ranks() << ": FAILED: " << what << "\n";
      std::cerr << os.str();
    }
    return ok;
  }
  /// Rank 0 prints a message line.
  void note(const std::string& what) const {
    if (reduce_.rank() == 0) std::cout << what << "\n" << std::flush;
  }
  /// Collective: totals over ranks, closing line, exit status.
  int finish() const {
    double counts[2] = {static_cast<double>(passed_), static_cast<double>(failed_)};
    reduce_.sum(std::span<double>(counts, 2));
    if (reduce_.rank() == 0)
      std::cout << static_cast<long>(counts[0]) << " passed, " << static_cast<long>(counts[1]) << " failed\n"
                << std::flush;
    return counts[1] > 0 ? 1 : 0;
  }

 private:
  const par::Reduction& reduce_;
  long passed_ = 0, failed_ = 0;
};

}  // namespace del::test
