// The MPI implementation of par::Communicator (built with SHOCKFRAC_MPI).
#if SHOCKFRAC_MPI
#include "par/communicator.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <mpi.h>
#include <stdexcept>
#include <string>

namespace shockfrac::par {
namespace {

template <class T>
MPI_Datatype datatype();
template <>
MPI_Datatype datatype<double>() {
  return MPI_DOUBLE;
}
template <>
MPI_Datatype datatype<std::int64_t>() {
  return MPI_INT64_T;
}
template <>
MPI_Datatype datatype<std::uint8_t>() {
  return MPI_UINT8_T;
}
template <>
MPI_Datatype datatype<int>() {
  return MPI_INT;
}

bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// MPI counts and displacements are int: a larger message is refused rather than truncated.
int mpi_count(std::size_t n, const char* what) {
  if (n > std::size_t(std::numeric_limits<int>::max()))
    throw std::runtime_error(std::string("MPI: ") + what + ": " + std::to_string(n) +
                             " values exceed MPI's int count (2^31 - 1); use more ranks");
  return int(n);
}

} // namespace

bool built_with_mpi() {
  return true;
}

Session::Session(int& argc, char**& argv) {
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED)
    std::fprintf(stderr, "shockfrac: warning: MPI gives thread level %d < MPI_THREAD_FUNNELED\n",
                 provided);
  (void)Communicator::world(); // MPI_COMM_WORLD from now on
}

Session::~Session() {
  if (mpi_running()) MPI_Finalize();
}

struct Communicator::Handle {
  MPI_Comm comm = MPI_COMM_NULL;
  bool owned = false;
  ~Handle() {
    if (owned && comm != MPI_COMM_NULL && mpi_running()) MPI_Comm_free(&comm);
  }
};

Communicator::Communicator(std::unique_ptr<Handle> handle) : handle_(std::move(handle)) {
  if (handle_ && handle_->comm != MPI_COMM_NULL && mpi_running()) {
    MPI_Comm_rank(handle_->comm, &rank_);
    MPI_Comm_size(handle_->comm, &size_);
  }
}
Communicator::~Communicator() = default;
Communicator::Communicator(Communicator&&) noexcept = default;
Communicator& Communicator::operator=(Communicator&&) noexcept = default;

Communicator& Communicator::world() {
  static Communicator w{nullptr};
  if (mpi_running() && !w.handle_)
    w = Communicator(std::make_unique<Handle>(MPI_COMM_WORLD, false));
  return w;
}

Communicator Communicator::cartesian(const std::array<int, 3>& dims, CartesianPlace& place) const {
  place = {};
  place.dims = dims;
  if (!handle_) return Communicator(nullptr);
  int d[3] = {dims[0], dims[1], dims[2]}, periodic[3] = {0, 0, 0};
  auto h = std::make_unique<Handle>();
  h->owned = true;
  check(MPI_Cart_create(handle_->comm, 3, d, periodic, 0, &h->comm), "MPI_Cart_create");
  Communicator cart(std::move(h));
  int c[3] = {0, 0, 0};
  MPI_Cart_coords(cart.handle_->comm, cart.rank_, 3, c);
  for (int a = 0; a < 3; ++a) {
    place.coords[std::size_t(a)] = c[a];
    int lo = MPI_PROC_NULL, hi = MPI_PROC_NULL;
    MPI_Cart_shift(cart.handle_->comm, a, 1, &lo, &hi);
    place.neighbours[std::size_t(2 * a)] = lo == MPI_PROC_NULL ? -1 : lo;
    place.neighbours[std::size_t(2 * a + 1)] = hi == MPI_PROC_NULL ? -1 : hi;
  }
  return cart;
}

namespace {
double reduce(const void* handle, double x, MPI_Op op) {
  double out = x;
  if (handle) MPI_Allreduce(&x, &out, 1, MPI_DOUBLE, op, *static_cast<const MPI_Comm*>(handle));
  return out;
}
} // namespace

double Communicator::min(double x) const {
  return reduce(handle_ ? &handle_->comm : nullptr, x, MPI_MIN);
}
double Communicator::max(double x) const {
  return reduce(handle_ ? &handle_->comm : nullptr, x, MPI_MAX);
}
double Communicator::sum(double x) const {
  return reduce(handle_ ? &handle_->comm : nullptr, x, MPI_SUM);
}

void Communicator::sum(std::span<double> values) const {
  if (handle_ && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), mpi_count(values.size(), "MPI_Allreduce"),
                  MPI_DOUBLE, MPI_SUM, handle_->comm);
}

void Communicator::sum(std::span<std::int64_t> values) const {
  if (handle_ && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), mpi_count(values.size(), "MPI_Allreduce"),
                  MPI_INT64_T, MPI_SUM, handle_->comm);
}

void Communicator::min(std::span<double> values) const {
  if (handle_ && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), mpi_count(values.size(), "MPI_Allreduce"),
                  MPI_DOUBLE, MPI_MIN, handle_->comm);
}

std::vector<double> Communicator::all_gather(std::span<const double> values) const {
  if (!handle_) return {values.begin(), values.end()};
  const int count = mpi_count(values.size(), "MPI_Allgatherv");
  const auto ranks = static_cast<std::size_t>(size_);
  std::vector<int> counts(ranks, 0), offsets(ranks, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, handle_->comm);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r)
    offsets[std::size_t(r)] = mpi_count(total, "MPI_Allgatherv"), total += counts[std::size_t(r)];
  std::vector<double> all(total);
  MPI_Allgatherv(values.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, handle_->comm);
  return all;
}

std::vector<double> Communicator::gather(std::span<const double> values) const {
  if (!handle_) return {values.begin(), values.end()};
  const int count = mpi_count(values.size(), "MPI_Gatherv");
  std::vector<int> counts(root() ? std::size_t(size_) : 0), offsets;
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, handle_->comm);
  std::vector<double> all;
  if (root()) {
    offsets.assign(std::size_t(size_), 0);
    std::size_t total = 0;
    for (int r = 0; r < size_; ++r)
      offsets[std::size_t(r)] = mpi_count(total, "MPI_Gatherv"), total += counts[std::size_t(r)];
    all.resize(total);
  }
  MPI_Gatherv(values.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
              MPI_DOUBLE, 0, handle_->comm);
  return all;
}

void Communicator::broadcast(std::vector<std::uint8_t>& bytes) const {
  if (!handle_) return;
  std::uint64_t size = bytes.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, handle_->comm);
  bytes.resize(size);
  constexpr std::size_t chunk = std::size_t(1) << 30; // under MPI's int count
  for (std::size_t at = 0; at < size; at += chunk)
    check(MPI_Bcast(bytes.data() + at, int(std::min(chunk, size - at)), MPI_UINT8_T, 0,
                    handle_->comm),
          "MPI_Bcast");
}

void Communicator::barrier() const {
  if (handle_) MPI_Barrier(handle_->comm);
}

void Communicator::abort(int code, std::string_view message) const {
  std::fprintf(stderr, "%.*s\n", int(message.size()), message.data());
  std::fflush(stderr);
  if (handle_) MPI_Abort(handle_->comm, code);
  std::_Exit(code);
}

struct MessageBatch::Impl {
  MPI_Comm comm = MPI_COMM_NULL;
  std::vector<MPI_Request> requests;
};

MessageBatch::MessageBatch(const Communicator& comm) : impl_(std::make_unique<Impl>()) {
  if (comm.handle_) impl_->comm = comm.handle_->comm;
}

MessageBatch::~MessageBatch() {
  if (!impl_->requests.empty()) wait();
}

template <class T>
void MessageBatch::send(std::span<const T> data, int destination, int tag) {
  if (impl_->comm == MPI_COMM_NULL) throw std::logic_error("par: send on a one-rank run");
  MPI_Request r;
  check(MPI_Isend(data.data(), mpi_count(data.size(), "MPI_Isend"), datatype<T>(), destination, tag,
                  impl_->comm, &r),
        "MPI_Isend");
  impl_->requests.push_back(r);
}

template <class T>
void MessageBatch::receive(std::span<T> data, int source, int tag) {
  if (impl_->comm == MPI_COMM_NULL) throw std::logic_error("par: receive on a one-rank run");
  MPI_Request r;
  check(MPI_Irecv(data.data(), mpi_count(data.size(), "MPI_Irecv"), datatype<T>(), source, tag,
                  impl_->comm, &r),
        "MPI_Irecv");
  impl_->requests.push_back(r);
}

void MessageBatch::wait() {
  check(MPI_Waitall(int(impl_->requests.size()), impl_->requests.data(), MPI_STATUSES_IGNORE),
        "MPI_Waitall");
  impl_->requests.clear();
}

template void MessageBatch::send<double>(std::span<const double>, int, int);
template void MessageBatch::send<std::int64_t>(std::span<const std::int64_t>, int, int);
template void MessageBatch::send<std::uint8_t>(std::span<const std::uint8_t>, int, int);
template void MessageBatch::send<int>(std::span<const int>, int, int);
template void MessageBatch::receive<double>(std::span<double>, int, int);
template void MessageBatch::receive<std::int64_t>(std::span<std::int64_t>, int, int);
template void MessageBatch::receive<std::uint8_t>(std::span<std::uint8_t>, int, int);
template void MessageBatch::receive<int>(std::span<int>, int, int);

} // namespace shockfrac::par
#endif
