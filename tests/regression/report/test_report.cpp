// `shockfrac run --report` and `shockfrac report`: report.html is one self-contained page (every
// image a data URI, nothing fetched), and headless Chromium loads every image of it: an inline
// script writes each image's naturalWidth into the DOM, read back with --dump-dom. Axisymmetric
// coupled run and 3D slice (plot_damage.py's symmetry-plane path).
#include "support/child_process.hpp"
#include "support/file_text.hpp"
#include "support/temp_dir.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace shockfrac;

namespace {

const fs::path chromium = "/usr/bin/chromium";

/// The images of the page and their naturalWidth in Chromium (0: not loaded), from --dump-dom.
/// A broken image is appended to the copy that is loaded, to check the check itself.
std::vector<int> loaded_widths(const fs::path& page) {
  std::string html = test::file_text(page);
  const std::string probe =
      R"(<img id="broken" src="data:image/png;base64,AAAA"><pre id="check"></pre><script>)"
      R"(window.addEventListener("load", function () { var w = [];)"
      R"(for (const i of document.images) w.push(i.complete ? i.naturalWidth : 0);)"
      R"(document.getElementById("check").textContent = "image" + "-widths=" + w.join(";"); });)"
      R"(</script></body>)";
  html.replace(html.rfind("</body>"), 7, probe);
  const fs::path copy = page.parent_path() / "report_check.html";
  std::ofstream(copy) << html;
  const std::string command = chromium.string() +
                              " --headless --disable-gpu --no-sandbox --virtual-time-budget=20000"
                              " --dump-dom 'file://" +
                              copy.string() + "' 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string dom;
  std::array<char, 65536> buf{};
  while (pipe && std::fgets(buf.data(), buf.size(), pipe.get())) dom += buf.data();
  std::smatch m;
  std::vector<int> widths;
  if (std::regex_search(dom, m, std::regex("image-widths=([0-9;]*)"))) {
    std::stringstream list(m[1].str());
    for (std::string w; std::getline(list, w, ';');) widths.push_back(std::stoi(w));
  }
  return widths;
}

void expect_self_contained(const fs::path& page, std::size_t min_images) {
  ASSERT_TRUE(fs::exists(page));
  const std::string html = test::file_text(page);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  const std::regex img("<img src=\"([^\"]{0,30})");
  std::size_t images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it, ++images)
    EXPECT_EQ((*it)[1].str().rfind("data:image/png;base64,", 0), 0u) << (*it)[1].str();
  EXPECT_GE(images, min_images);
  if (!fs::exists(chromium)) {
    GTEST_SKIP() << "chromium is not installed (Debian package chromium, scripts/install-deps.sh): "
                    "the page's images were not loaded in a browser";
  }
  const auto widths = loaded_widths(page);
  ASSERT_EQ(widths.size(), images + 1) << "Chromium did not report every image";
  for (std::size_t i = 0; i < images; ++i) EXPECT_GT(widths[i], 0) << "image " << i;
  EXPECT_EQ(widths.back(), 0) << "the deliberately broken image was reported as loaded";
}

} // namespace

TEST(RunReport, CoupledRunWithReportFlag) {
  const fs::path out = test::scratch_dir("report_coupled");
  fs::remove_all(out);
  const auto r = test::run_program(
      {"run", std::string(SHOCKFRAC_SOURCE_DIR) + "/cases/tutorials/validation.yaml", "--out",
       out.string(), "--quiet", "--report", "--set", "solid.h=0.3 mm", "--set",
       "fluid.grid.h=0.3 mm", "--set", "time.end=6 us"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  // history, two probes, the damage picture
  expect_self_contained(out / "report.html", 4);
  const std::string html = test::file_text(out / "report.html");
  for (const char* section : {"Energy budget", "Over time", "Probes: profiles at the output times",
                              "Damage at the last snapshot", "Performance"})
    EXPECT_NE(html.find(section), std::string::npos) << section;
}

TEST(RunReport, SliceReportShowsTheSymmetryPlanes) {
  const fs::path out = test::scratch_dir("report_slice");
  fs::remove_all(out);
  const auto r = test::run_program(
      {"run", std::string(SHOCKFRAC_SOURCE_DIR) + "/cases/solid_pulse_slice.yaml", "--out",
       out.string(), "--quiet", "--set", "geometry=3d", "--set", "solid.h=0.5 mm", "--set",
       "time.end=1 us", "--set", "output.every=0.5 us"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = test::run_program({"report", out.string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  expect_self_contained(out / "report.html", 2);
  EXPECT_NE(test::file_text(out / "report.html").find("Damage at the last snapshot</h2>\n<figure>"),
            std::string::npos);
}

TEST(RunReport, FolderWithoutSummaryIsRefused) {
  const fs::path empty = test::scratch_dir("report_empty");
  fs::create_directories(empty);
  const auto r = test::run_program({"report", empty.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("summary.json"), std::string::npos) << r.err;
}
