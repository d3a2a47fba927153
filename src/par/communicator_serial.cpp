// par::Communicator without MPI (SHOCKFRAC_MPI off): one rank; messages have no peer.
#if !SHOCKFRAC_MPI
#include "par/communicator.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace shockfrac::par {

bool built_with_mpi() {
  return false;
}

Session::Session(int&, char**&) {}
Session::~Session() = default;

struct Communicator::Handle {};

Communicator::Communicator(std::unique_ptr<Handle> handle) : handle_(std::move(handle)) {}
Communicator::~Communicator() = default;
Communicator::Communicator(Communicator&&) noexcept = default;
Communicator& Communicator::operator=(Communicator&&) noexcept = default;

Communicator& Communicator::world() {
  static Communicator w{nullptr};
  return w;
}

Communicator Communicator::cartesian(const std::array<int, 3>& dims, CartesianPlace& place) const {
  if (dims[0] * dims[1] * dims[2] != 1)
    throw std::logic_error("par: a Cartesian topology of more than one rank without MPI");
  place = {};
  return Communicator(nullptr);
}

double Communicator::min(double x) const {
  return x;
}
double Communicator::max(double x) const {
  return x;
}
double Communicator::sum(double x) const {
  return x;
}
void Communicator::sum(std::span<double>) const {}
void Communicator::sum(std::span<std::int64_t>) const {}
void Communicator::min(std::span<double>) const {}
std::vector<double> Communicator::gather(std::span<const double> values) const {
  return {values.begin(), values.end()};
}
std::vector<double> Communicator::all_gather(std::span<const double> values) const {
  return {values.begin(), values.end()};
}
void Communicator::barrier() const {}
void Communicator::broadcast(std::vector<std::uint8_t>&) const {}

void Communicator::abort(int code, std::string_view message) const {
  std::fprintf(stderr, "%.*s\n", int(message.size()), message.data());
  std::fflush(stderr);
  std::_Exit(code);
}

struct MessageBatch::Impl {};
MessageBatch::MessageBatch(const Communicator&) : impl_(std::make_unique<Impl>()) {}
MessageBatch::~MessageBatch() = default;
template <class T>
void MessageBatch::send(std::span<const T>, int, int) {
  throw std::logic_error("par: send on a one-rank run");
}
template <class T>
void MessageBatch::receive(std::span<T>, int, int) {
  throw std::logic_error("par: receive on a one-rank run");
}
void MessageBatch::wait() {}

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
