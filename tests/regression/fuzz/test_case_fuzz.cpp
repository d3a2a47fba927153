// Fuzzed case and study files (issue 17 item 5): every published case and study, mutated 500
// times each with fixed seeds (10,000 in all), loads as `check` loads it or is refused with an
// InputError naming a key or a line; no other exception, no hang, no non-finite resolved value.
#include "core/error.hpp"
#include "fuzz_checks.hpp"
#include "io/case.hpp"
#include "io/study_file.hpp"
#include "run/case_warnings.hpp"
#include "study/study.hpp"
#include "support/file_text.hpp"
#include "text_mutator.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <stdexcept>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

constexpr int mutations_per_file = 500; // 20 published files
constexpr int study_points_checked = 3; // the first points of each study: base case and overrides

std::vector<fs::path> published_files() {
  std::vector<fs::path> files;
  for (const char* folder : {"cases", "cases/studies"})
    for (const auto& entry : fs::directory_iterator(fs::path(SHOCKFRAC_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// What `check` does after loading, without meshing: the impossible-case errors, the warnings, and
// the resolved case, which must be finite and read back unchanged.
void check_loaded(const io::CaseOptions& c) {
  run::refuse_impossible_case(c);
  (void)run::case_warnings(c);
  const std::string resolved = io::resolved_case_yaml(c);
  if (const std::string bad = test::non_finite_value(resolved); !bad.empty())
    throw std::logic_error("non-finite value in the resolved case: " + bad);
  std::string again;
  try {
    again = io::resolved_case_yaml(io::parse_case(resolved, "case.resolved.yaml"));
  } catch (const InputError& e) {
    throw std::logic_error(std::string("the resolved case is refused: ") + e.what());
  }
  if (again != resolved)
    throw std::logic_error("the resolved case reads back different:\n" + resolved + "\n" + again);
}

void load_case_text(const std::string& text, const fs::path& file) {
  check_loaded(io::parse_case(text, file.string(), {}, file.parent_path()));
}

// As `shockfrac study` prepares its runs: the study, then the base case of each point.
void load_study_text(const std::string& text, const fs::path& file) {
  const io::StudyOptions s = io::parse_study(text, file);
  const auto points = study::study_points(s);
  for (std::size_t i = 0; i < points.size() && i < study_points_checked; ++i)
    check_loaded(io::load_case(s.base, points[i].overrides));
}

class CaseFuzz : public testing::TestWithParam<fs::path> {};

TEST_P(CaseFuzz, EveryMutantLoadsOrIsRefusedWithAKeyOrLine) {
  const fs::path file = GetParam();
  const auto files = published_files();
  const auto file_index =
      static_cast<std::uint64_t>(std::find(files.begin(), files.end(), file) - files.begin());
  const bool is_study = file.parent_path().filename() == "studies";
  const std::string original = test::file_text(file);
  int loaded = 0, refused = 0, broken = 0;
  double slowest = 0.0;
  const int count = test::fuzz_count(mutations_per_file);
  const bool show_refusals = std::getenv("SHOCKFRAC_FUZZ_SHOW") != nullptr; // to read them all
  for (int i = 0; i < count; ++i) {
    auto rng = test::fuzz_rng(file_index, static_cast<std::uint64_t>(i));
    const test::Mutant mutant = test::mutate_yaml(original, rng);
    const auto outcome = test::fuzz_outcome(
        [&] { is_study ? load_study_text(mutant.text, file) : load_case_text(mutant.text, file); },
        test::names_key_or_line);
    slowest = std::max(slowest, outcome.seconds);
    switch (outcome.kind) {
    case test::FuzzOutcome::Kind::loaded:
      ++loaded;
      break;
    case test::FuzzOutcome::Kind::refused:
      ++refused;
      if (show_refusals) std::printf("%s\n", outcome.message.c_str());
      break;
    case test::FuzzOutcome::Kind::broken:
      if (++broken <= 5)
        ADD_FAILURE() << file.filename() << " mutant " << i << ":\n"
                      << mutant.edits << "-> " << outcome.message;
    }
  }
  EXPECT_EQ(broken, 0) << "of " << count << " mutants";
  EXPECT_GT(refused, count / 4) << "the mutations should break most files";
  std::printf("%s: %d mutants, %d loaded, %d refused, %d broken, slowest %.3g s\n",
              file.filename().c_str(), count, loaded, refused, broken, slowest);
}

std::string test_name(const testing::TestParamInfo<fs::path>& info) {
  std::string name =
      info.param.parent_path().filename().string() + "_" + info.param.stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Published, CaseFuzz, testing::ValuesIn(published_files()), test_name);

TEST(CaseFuzz, TenThousandMutantsInAll) {
  EXPECT_GE(published_files().size() * mutations_per_file, 10000u);
}

} // namespace
