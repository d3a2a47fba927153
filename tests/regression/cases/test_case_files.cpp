// Every shipped case in cases/ is a valid case file, and its resolved form loads back unchanged.
#include "io/case.hpp"
#include "io/study_file.hpp"
#include "study/study.hpp"

#include <filesystem>
#include <gtest/gtest.h>

using namespace shockfrac;
namespace fs = std::filesystem;

TEST(ShippedCases, EveryCaseLoadsAndResolvesStably) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SHOCKFRAC_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    io::CaseOptions c = io::load_case(entry.path());
    const std::string resolved = io::resolved_case_yaml(c);
    EXPECT_EQ(io::resolved_case_yaml(io::parse_case(resolved, "resolved")), resolved);
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(ShippedCases, EveryStudyLoadsAndEveryPointResolves) {
  int count = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(SHOCKFRAC_SOURCE_DIR) / "cases" / "studies")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const io::StudyOptions s = io::load_study(entry.path());
    for (const auto& point : study::study_points(s))
      EXPECT_NO_THROW(io::load_case(s.base, point.overrides));
    ++count;
  }
  EXPECT_GE(count, 5);
}
