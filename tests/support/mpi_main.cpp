// main() of every MPI test program (tests/support/mpi_test.hpp).
#include "tests/support/mpi_test.hpp"

int main(int argc, char** argv) {
  del::par::MpiSession session(argc, argv);
  int status = 1;
  {  // everything that talks to MPI ends before the session finalises it
    del::par::MpiComm comm;
    del::par::MpiReduction reduce(comm);
    del::test::MpiCheck check(reduce);
    del::test::run_mpi_test({session, comm, reduce, check});
    status = check.finish();
  }
  return status;
}
