// Fuzzed trace CSV files (issue 17 item 5): the shipped traces, mutated with fixed seeds (numbers,
// headers, units, lines), are read or refused with an InputError naming the file and line; a trace
// that is read has finite, increasing samples and gives a finite incident waveform.
#include "core/error.hpp"
#include "fuzz_checks.hpp"
#include "support/temp_dir.hpp"
#include "text_mutator.hpp"
#include "waveform/features.hpp"
#include "waveform/trace.hpp"
#include "waveform/waveform.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <stdexcept>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

constexpr int mutations_per_trace = 1000;
constexpr std::size_t lines_kept = 240; // the shipped traces shortened: the edits hit the head

std::string head_of(const fs::path& file) {
  std::ifstream in(file);
  std::string text, line;
  for (std::size_t n = 0; n < lines_kept && std::getline(in, line); ++n) text += line + "\n";
  return text;
}

// Reading as a case does: the samples, then the waveform from the onset on and its features.
void read_and_build(const fs::path& file, const waveform::TraceUnits& units) {
  const waveform::TraceSamples s = waveform::read_trace_csv(file.string(), units);
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i]) || !std::isfinite(s.p[i]))
      throw std::logic_error("a non-finite sample was read");
    if (i > 0 && !(s.t[i] > s.t[i - 1])) throw std::logic_error("times do not increase");
  }
  waveform::WaveformSpec spec;
  spec.trace = file.string();
  spec.trace_time_unit = units.time;
  spec.trace_pressure_unit = units.pressure;
  spec.onset_auto = true;
  const waveform::Waveform w = waveform::make_waveform(spec);
  const waveform::WaveformFeatures f = waveform::features(w);
  if (!std::isfinite(w.duration()) || !std::isfinite(f.p_peak) || !std::isfinite(f.t_r) ||
      !std::isfinite(w.pressure(0.5 * w.duration())))
    throw std::logic_error("the waveform of a trace that was read is not finite");
}

// A refusal names the file and the line, or the onset key, or says that the whole file has too
// few samples.
bool names_line(const std::string& message) {
  static const std::regex located(
      R"(^trace '[^']*'(, line [0-9]+: |: onset|: expected at least 2 samples))");
  return std::regex_search(message, located);
}

class TraceFuzz : public testing::TestWithParam<const char*> {};

TEST_P(TraceFuzz, EveryMutantIsReadOrRefusedWithItsLine) {
  const fs::path source = fs::path(SHOCKFRAC_SOURCE_DIR) / GetParam();
  const std::string original = head_of(source);
  const fs::path dir = test::scratch_dir("trace_fuzz");
  fs::create_directories(dir);
  const fs::path file = dir / source.filename();
  std::uint64_t stream = 1000; // the file's own seeds: its name's characters summed
  for (const char* c = GetParam(); *c; ++c) stream += static_cast<unsigned char>(*c);
  int read = 0, refused = 0, broken = 0;
  const int count = test::fuzz_count(mutations_per_trace);
  for (int i = 0; i < count; ++i) {
    auto rng = test::fuzz_rng(stream, static_cast<std::uint64_t>(i));
    const test::Mutant mutant = test::mutate_csv(original, rng);
    std::ofstream(file, std::ios::binary) << mutant.text;
    // Every third mutant is read with units given by the case (header units must agree).
    const waveform::TraceUnits units =
        i % 3 == 0 ? waveform::TraceUnits{"us", "MPa"} : waveform::TraceUnits{};
    const auto outcome = test::fuzz_outcome([&] { read_and_build(file, units); }, names_line);
    switch (outcome.kind) {
    case test::FuzzOutcome::Kind::loaded:
      ++read;
      break;
    case test::FuzzOutcome::Kind::refused:
      ++refused;
      break;
    case test::FuzzOutcome::Kind::broken:
      if (++broken <= 5)
        ADD_FAILURE() << GetParam() << " mutant " << i << ":\n"
                      << mutant.edits << "-> " << outcome.message;
    }
  }
  fs::remove_all(dir);
  EXPECT_EQ(broken, 0) << "of " << count << " mutants";
  EXPECT_GT(read, count / 10) << "some mutants should still be traces";
  EXPECT_GT(refused, count / 10) << "the mutations should break many traces";
  std::printf("%s: %d mutants, %d read, %d refused, %d broken\n", GetParam(), count, read, refused,
              broken);
}

INSTANTIATE_TEST_SUITE_P(Shipped, TraceFuzz,
                         testing::Values("cases/traces/hydrophone_example.csv",
                                         "tests/data/sw_a4_2ns.csv",
                                         "tests/data/trace_triangle_us_MPa.csv"),
                         [](const auto& param) { return std::to_string(param.index); });

} // namespace
