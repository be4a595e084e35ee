#pragma once
// The shared main of the MPI test programs (tests/support/mpi_main.cpp, run under mpiexec): it
// opens the MPI session, the world communicator, its reduction and the rank-aware check
// counter, calls the program's run_mpi_test on every rank, and returns MpiCheck::finish's
// status (non-zero on every rank when any check failed on any rank).
#include "libdel/parallel/mpi_context.hpp"
#include "libdel/parallel/mpi_reduction.hpp"
#include "tests/support/mpi_check.hpp"

namespace del::test {

struct MpiTest {
  par::MpiSession& session;
  par::MpiComm& comm;
  par::MpiReduction& reduce;
  MpiCheck& check;
};

/// The checks of one MPI test program (each defines it once), run on every rank.
void run_mpi_test(const MpiTest& t);

}  // namespace del::test
