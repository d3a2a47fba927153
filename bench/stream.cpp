// This machine's memory bandwidth, STREAM-like: copy (a = b), scale (a = s b), add (a = b + c),
// triad (a = b + s c) and a read-only sum over arrays of 2^24 doubles (128 MiB each, far larger
// than any cache), on 1 and 2 threads (static OpenMP split, first touch by the same split).
// Counters: GB_per_s as STREAM counts it (the bytes named in the kernel: copy and scale 16 per
// element, add and triad 24, sum 8) over the wall time; GB_per_s_wa with the write-allocate read
// of the destination counted too (what the memory bus carries with ordinary stores: +8 per
// element); GB_per_s_cpu the named bytes over the process CPU time / threads (the figure while
// the threads run, less sensitive to a shared machine; as cpu_ns_per_cell_stage in fluid_stage).
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <omp.h>
#include <vector>

namespace {

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

constexpr std::ptrdiff_t elements = std::ptrdiff_t(1) << 24;

enum class Kernel { copy, scale, add, triad, sum };

struct Arrays {
  std::vector<double> a, b, c;
  explicit Arrays(int threads) : a(elements), b(elements), c(elements) {
    // First touch by the threads that use each part (matters on NUMA machines).
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < elements; ++i) a[i] = 1.0, b[i] = 2.0, c[i] = 0.5;
  }
};

double run_kernel(Kernel k, Arrays& x, int threads) {
  double* __restrict a = x.a.data();
  const double* __restrict b = x.b.data();
  const double* __restrict c = x.c.data();
  const double s = 3.0;
  double total = 0.0;
  switch (k) {
  case Kernel::copy:
#pragma omp parallel for simd num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < elements; ++i) a[i] = b[i];
    break;
  case Kernel::scale:
#pragma omp parallel for simd num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < elements; ++i) a[i] = s * b[i];
    break;
  case Kernel::add:
#pragma omp parallel for simd num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < elements; ++i) a[i] = b[i] + c[i];
    break;
  case Kernel::triad:
#pragma omp parallel for simd num_threads(threads) schedule(static)
    for (std::ptrdiff_t i = 0; i < elements; ++i) a[i] = b[i] + s * c[i];
    break;
  case Kernel::sum:
#pragma omp parallel for simd num_threads(threads) schedule(static) reduction(+ : total)
    for (std::ptrdiff_t i = 0; i < elements; ++i) total += b[i];
    break;
  }
  return total;
}

// Bytes per element as STREAM counts them, and the destination's write-allocate read.
double named_bytes(Kernel k) {
  switch (k) {
  case Kernel::copy:
  case Kernel::scale:
    return 16;
  case Kernel::add:
  case Kernel::triad:
    return 24;
  case Kernel::sum:
    return 8;
  }
  return 0;
}
double write_allocate_bytes(Kernel k) {
  return k == Kernel::sum ? 0 : 8;
}

void BM_Stream(benchmark::State& state) {
  const auto kernel = Kernel(state.range(0));
  const int threads = int(state.range(1));
  Arrays x(threads);
  run_kernel(kernel, x, threads); // warm-up
  double wall = 0.0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(run_kernel(kernel, x, threads));
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const double cpu = process_cpu_s() - cpu0;
  const double gb = double(elements) * double(state.iterations()) / 1e9;
  state.counters["GB_per_s"] = named_bytes(kernel) * gb / wall;
  state.counters["GB_per_s_wa"] = (named_bytes(kernel) + write_allocate_bytes(kernel)) * gb / wall;
  state.counters["GB_per_s_cpu"] = named_bytes(kernel) * gb / (cpu / threads);
  state.counters["threads"] = threads;
  benchmark::DoNotOptimize(x.a.data());
}

} // namespace

// kernel: 0 copy, 1 scale, 2 add, 3 triad, 4 sum.
BENCHMARK(BM_Stream)
    ->ArgNames({"kernel", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}})
    ->Iterations(20)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
