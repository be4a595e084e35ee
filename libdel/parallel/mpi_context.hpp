#pragma once
// RAII for MPI (docs/architecture.md, "Parallel design"): `MpiSession` brackets MPI_Init_thread /
// MPI_Finalize for one program, `MpiComm` owns a duplicated communicator so that the library's
// messages can never match a user's or another library's on the same ranks. Only this folder
// includes <mpi.h>; callers see `MpiComm::handle()` as an opaque MPI_Comm.
#include <mpi.h>

namespace del::par {

/// Initialises MPI for the lifetime of the object (thread level MPI_THREAD_FUNNELED: only the
/// main thread calls MPI). If MPI is already initialised (a host program or a test harness did
/// it), the session neither initialises nor finalises: it only records that it did not.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  /// For callers without argc/argv (MPI-2 permits null arguments).
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// True when this object called MPI_Init_thread (and will call MPI_Finalize).
  [[nodiscard]] bool owns_mpi() const { return owns_; }

 private:
  void init(int* argc, char*** argv);
  bool owns_ = false;
};

/// An owned duplicate of a communicator (MPI_Comm_dup / MPI_Comm_free), with MPI errors
/// returned instead of aborting so that they surface as del::Error (exit 1) with a message.
class MpiComm {
 public:
  /// Duplicates `parent` (default MPI_COMM_WORLD). Collective over `parent`.
  explicit MpiComm(MPI_Comm parent = MPI_COMM_WORLD);
  ~MpiComm();
  MpiComm(MpiComm&& other) noexcept;
  MpiComm& operator=(MpiComm&& other) noexcept;
  MpiComm(const MpiComm&) = delete;
  MpiComm& operator=(const MpiComm&) = delete;

  [[nodiscard]] MPI_Comm handle() const { return comm_; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

 private:
  void release() noexcept;
  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
};

/// Throws del::Error (exit 1) naming `what` and MPI's error string when `code` != MPI_SUCCESS.
void mpi_check(int code, const char* what);

}  // namespace del::par
