// The solid verification runs single-threaded: deterministic and immune to a loaded CI machine
// (thread-count independence is a unit test).
#include <omp.h>

namespace {
const int single_thread = [] {
  omp_set_num_threads(1);
  return 1;
}();
} // namespace
