// VTK writers: the XML names every array with the offsets at which its binary block really starts,
// the blocks hold the values written, and the .pvd lists datasets in order.
#include "core/error.hpp"
#include "io/vtk.hpp"
#include "support/temp_dir.hpp"

#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;

namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The binary block of the array named `name`: [uint64 bytes][data] at its offset after '_'.
template <class T>
std::vector<T> appended_array(const std::string& file, const std::string& name) {
  std::smatch m;
  std::regex pattern("Name=\"" + name + "\"[^>]*offset=\"([0-9]+)\"");
  if (!std::regex_search(file, m, pattern)) return {};
  const std::size_t start =
      file.find("<AppendedData encoding=\"raw\">\n_") + 31 + std::stoull(m[1]);
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, file.data() + start, sizeof bytes);
  std::vector<T> values(bytes / sizeof(T));
  std::memcpy(values.data(), file.data() + start + sizeof bytes, bytes);
  return values;
}

} // namespace

TEST(Vtk, RectilinearGridRoundTrip) {
  const fs::path path = shockfrac::test::scratch_dir("vtk") / "grid.vtr";
  std::vector<double> x{0, 1, 2, 4}, y{0, 0.5, 1}, z{0};
  std::vector<double> p(6), v(18);
  for (int i = 0; i < 6; ++i) p[i] = 1e5 + i;
  for (int i = 0; i < 18; ++i) v[i] = 0.25 * i;
  std::vector<io::VtkField> fields{{"p", 1, p}, {"velocity", 3, v}};
  io::write_vtr(path, x, y, z, fields);
  const std::string file = read_all(path);
  EXPECT_NE(file.find("WholeExtent=\"0 3 0 2 0 0\""), std::string::npos);
  auto p_back = appended_array<float>(file, "p");
  ASSERT_EQ(p_back.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(p_back[i], static_cast<float>(p[i]));
  auto v_back = appended_array<float>(file, "velocity");
  ASSERT_EQ(v_back.size(), 18u);
  EXPECT_FLOAT_EQ(v_back[17], 4.25f);
  auto x_back = appended_array<double>(file, "x");
  EXPECT_EQ(x_back, x);
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(Vtk, UnstructuredGridAndWrongSizesRefused) {
  const fs::path path = shockfrac::test::scratch_dir("vtk") / "tri.vtu";
  std::vector<double> points{0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::int64_t> connectivity{0, 1, 2}, offsets{3};
  std::vector<std::uint8_t> types{5};
  std::vector<double> d{0.3};
  std::vector<io::VtkField> cells{{"D", 1, d}};
  io::write_vtu(path, {points, connectivity, offsets, types}, {}, cells);
  const std::string file = read_all(path);
  EXPECT_NE(file.find("NumberOfPoints=\"3\" NumberOfCells=\"1\""), std::string::npos);
  EXPECT_EQ(appended_array<std::int64_t>(file, "connectivity"), connectivity);
  EXPECT_FLOAT_EQ(appended_array<float>(file, "D").at(0), 0.3f);
  std::vector<double> wrong{0.1, 0.2};
  std::vector<io::VtkField> bad{{"D", 1, wrong}};
  EXPECT_THROW(io::write_vtu(path, {points, connectivity, offsets, types}, {}, bad), Error);
}

TEST(Vtk, CollectionListsDatasetsInOrder) {
  const fs::path path = shockfrac::test::scratch_dir("vtk") / "run.pvd";
  io::PvdCollection pvd(path);
  pvd.add(0.0, "fluid_0000.vtr");
  pvd.add(5e-7, "fluid_0001.vtr");
  const std::string file = read_all(path);
  const auto first = file.find("timestep=\"0\" group=\"\" part=\"0\" file=\"fluid_0000.vtr\"");
  const auto second = file.find("timestep=\"5e-07\" group=\"\" part=\"0\" file=\"fluid_0001.vtr\"");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
}

TEST(Vtk, ComponentNamesAndTimeValueAreWritten) {
  const fs::path path = shockfrac::test::scratch_dir("vtk") / "named.vtu";
  std::vector<double> points{0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<std::int64_t> connectivity{0, 1, 2}, offsets{3};
  std::vector<std::uint8_t> types{5};
  std::vector<double> stress{1, 2, 3, 4, 5, 6};
  std::vector<io::VtkField> cells{{"stress", 6, stress, {"xx", "yy", "zz", "xy", "yz", "xz"}}};
  io::write_vtu(path, {points, connectivity, offsets, types}, {}, cells, 2.5e-6);
  const std::string file = read_all(path);
  EXPECT_NE(file.find(R"(ComponentName0="xx")"), std::string::npos) << file.substr(0, 800);
  EXPECT_NE(file.find(R"(ComponentName5="xz")"), std::string::npos);
  EXPECT_NE(file.find(R"(Name="TimeValue" NumberOfTuples="1")"), std::string::npos);
  EXPECT_EQ(appended_array<double>(file, "TimeValue"), std::vector<double>{2.5e-6});
  EXPECT_FLOAT_EQ(appended_array<float>(file, "stress").at(5), 6.0f);
  // Without a time, no field data.
  const fs::path grid = shockfrac::test::scratch_dir("vtk") / "timed.vtr";
  std::vector<double> x{0, 1}, y{0}, z{0}, p{1e5};
  std::vector<io::VtkField> fields{{"p", 1, p}};
  io::write_vtr(grid, x, y, z, fields, 1e-6);
  EXPECT_EQ(appended_array<double>(read_all(grid), "TimeValue"), std::vector<double>{1e-6});
  io::write_vtr(grid, x, y, z, fields);
  EXPECT_EQ(read_all(grid).find("FieldData"), std::string::npos);
}

TEST(Vtk, ParallelUnstructuredGridNamesItsArraysAndPieces) {
  const fs::path path = shockfrac::test::scratch_dir("vtk") / "solid.pvtu";
  std::vector<double> u{0, 0, 0}, d{0.5};
  std::vector<io::VtkField> points{{"displacement", 3, u, {"x", "r", "unused"}}};
  std::vector<io::VtkField> cells{{"D", 1, d}};
  const std::vector<std::string> pieces{"solid_0002_r0.vtu", "solid_0002_r1.vtu"};
  io::write_pvtu(path, points, cells, pieces);
  const std::string file = read_all(path);
  EXPECT_NE(file.find(R"(<VTKFile type="PUnstructuredGrid")"), std::string::npos);
  const auto point_data = file.find("<PPointData>"), cell_data = file.find("<PCellData>");
  const auto displacement = file.find(R"(Name="displacement" NumberOfComponents="3")");
  const auto damage = file.find(R"(Name="D" NumberOfComponents="1")");
  ASSERT_NE(displacement, std::string::npos);
  ASSERT_NE(damage, std::string::npos);
  EXPECT_LT(point_data, displacement); // each array in its block
  EXPECT_LT(displacement, cell_data);
  EXPECT_LT(cell_data, damage);
  EXPECT_NE(file.find(R"(ComponentName1="r")"), std::string::npos);
  EXPECT_NE(file.find(R"(<PDataArray type="Float64" Name="Points" NumberOfComponents="3"/>)"),
            std::string::npos);
  const auto first = file.find(R"(<Piece Source="solid_0002_r0.vtu"/>)");
  const auto second = file.find(R"(<Piece Source="solid_0002_r1.vtu"/>)");
  ASSERT_NE(first, std::string::npos);
  EXPECT_LT(first, second);
}
