// A thin RAII wrapper of MPI (design.md 6): the run's processes, a Cartesian topology, typed
// non-blocking messages of contiguous buffers, reductions, barrier and abort. A build without MPI
// (SHOCKFRAC_MPI off) has the same interface with one rank. Only src/par calls MPI itself.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace shockfrac::par {

/// Whether this build talks MPI (CMake option SHOCKFRAC_MPI).
bool built_with_mpi();

/// MPI's lifetime for main(): MPI_Init_thread (MPI_THREAD_FUNNELED: OpenMP threads inside a rank,
/// only the main thread sends) and MPI_Finalize. A no-op without MPI.
class Session {
public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

class Communicator;

/// Non-blocking messages posted together and completed by wait() (or the destructor).
/// The buffers must outlive the wait.
class MessageBatch {
public:
  explicit MessageBatch(const Communicator& comm);
  ~MessageBatch();
  MessageBatch(const MessageBatch&) = delete;
  MessageBatch& operator=(const MessageBatch&) = delete;
  template <class T>
  void send(std::span<const T> data, int destination, int tag);
  template <class T>
  void receive(std::span<T> data, int source, int tag);
  void wait();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Ranks of a Cartesian topology: dims and this rank's coordinates per axis, and the neighbour
/// rank on each side (x-, x+, y-, y+, z-, z+; -1 where the box touches the domain's boundary).
struct CartesianPlace {
  std::array<int, 3> dims{1, 1, 1};
  std::array<int, 3> coords{0, 0, 0};
  std::array<int, 6> neighbours{-1, -1, -1, -1, -1, -1};
};

class Communicator {
public:
  /// Every process of the run (one rank without MPI or before a Session).
  static Communicator& world();
  ~Communicator();
  Communicator(Communicator&&) noexcept;
  Communicator& operator=(Communicator&&) noexcept;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  /// A non-periodic Cartesian communicator of dims[0] x dims[1] x dims[2] ranks (no reordering:
  /// ranks keep their number) and this rank's place in it. dims must multiply to size().
  Communicator cartesian(const std::array<int, 3>& dims, CartesianPlace& place) const;

  double min(double x) const;
  double max(double x) const;
  double sum(double x) const;
  /// Element-wise sums, in place (every rank gets the same result).
  void sum(std::span<double> values) const;
  void sum(std::span<std::int64_t> values) const;
  /// Element-wise minima, in place (every rank gets the same result).
  void min(std::span<double> values) const;
  /// Rank 0 receives every rank's values, concatenated in rank order (others get an empty
  /// vector); sizes may differ between ranks.
  std::vector<double> gather(std::span<const double> values) const;
  /// Every rank receives every rank's values, concatenated in rank order (one collective);
  /// sizes may differ between ranks.
  std::vector<double> all_gather(std::span<const double> values) const;
  /// Rank 0's bytes on every rank (resized there; one collective, any size).
  void broadcast(std::vector<std::uint8_t>& bytes) const;
  void barrier() const;
  /// Stops every rank of the run with exit `code`, after printing `message` on stderr.
  [[noreturn]] void abort(int code, std::string_view message) const;

private:
  friend class MessageBatch;
  struct Handle;
  explicit Communicator(std::unique_ptr<Handle> handle);
  std::unique_ptr<Handle> handle_;
  int rank_ = 0, size_ = 1;
};

} // namespace shockfrac::par
