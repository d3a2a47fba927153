// The units parser: every unit the case files use, wrong dimensions, garbage.
#include "core/error.hpp"
#include "core/units.hpp"

#include <gtest/gtest.h>

using namespace shockfrac;
using namespace shockfrac::core;

namespace {
double si(const char* text, Dimension d) {
  return parse_quantity(text, d, "key");
}
std::string error_of(const char* text, Dimension d, const char* key = "shock.front") {
  try {
    parse_quantity(text, d, key);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Units, CaseFileUnits) {
  EXPECT_DOUBLE_EQ(si("10.34 mm", dim::length), 10.34e-3);
  EXPECT_DOUBLE_EQ(si("52 MPa", dim::pressure), 52e6);
  EXPECT_DOUBLE_EQ(si("1 GPa", dim::pressure), 1e9);
  EXPECT_DOUBLE_EQ(si("10 us", dim::time), 10e-6);
  EXPECT_DOUBLE_EQ(si("7.6e-4 us", dim::time), 7.6e-10);
  EXPECT_DOUBLE_EQ(si("30 min", dim::time), 1800.0); // output.checkpoint.wall
  EXPECT_DOUBLE_EQ(si("2 h", dim::time), 7200.0);
  EXPECT_DOUBLE_EQ(si("1000 kg/m3", dim::density), 1000.0);
  EXPECT_DOUBLE_EQ(si("1000 kg/m^3", dim::density), 1000.0);
  EXPECT_DOUBLE_EQ(si("1 g/cm3", dim::density), 1000.0);
  EXPECT_DOUBLE_EQ(si("27.4 GPa", dim::pressure), 27.4e9);
  EXPECT_DOUBLE_EQ(si("343 MPa", dim::pressure), 343e6);
  EXPECT_DOUBLE_EQ(si("0.27", dim::none), 0.27);
  EXPECT_DOUBLE_EQ(si("-3 mm", dim::length), -3e-3);
  EXPECT_DOUBLE_EQ(si("10us", dim::time), 10e-6);
  EXPECT_DOUBLE_EQ(si("4159 m/s", dim::velocity), 4159.0);
  EXPECT_DOUBLE_EQ(si("40 mJ", dim::energy), 40e-3);
  EXPECT_DOUBLE_EQ(si("100 kHz", dim::frequency), 1e5);
  EXPECT_DOUBLE_EQ(si("21.88 J/m2", dim::surface_energy), 21.88);
  EXPECT_DOUBLE_EQ(si("1 bar", dim::pressure), 1e5);
  EXPECT_DOUBLE_EQ(si("2 ns", dim::time), 2e-9);
  EXPECT_DOUBLE_EQ(si("3 ms", dim::time), 3e-3);
  EXPECT_DOUBLE_EQ(si("5 um", dim::length), 5e-6);
  EXPECT_DOUBLE_EQ(si("1 N/m2", dim::pressure), 1.0);
}

TEST(Units, WrongDimensionNamesKeyAndValue) {
  EXPECT_EQ(error_of("52 MPa", dim::length),
            "shock.front: expected a length, got '52 MPa' (a pressure)");
  EXPECT_NE(error_of("10", dim::time).find("expected a time"), std::string::npos);
  EXPECT_NE(error_of("10 mm", dim::none).find("expected a plain number"), std::string::npos);
}

TEST(Units, GarbageIsRefused) {
  for (const char* bad :
       {"", "mm", "ten mm", "10 parsecs", "10 mm mm", "1 kg//m3", "1 m^x", "nan m", "1e999 m"}) {
    EXPECT_FALSE(error_of(bad, dim::length).empty()) << "accepted '" << bad << "'";
  }
  EXPECT_NE(error_of("10 parsecs", dim::length).find("unknown unit 'parsecs'"), std::string::npos);
}

TEST(Units, FormatRoundTrips) {
  for (auto [value, d] : {std::pair{0.01034, dim::length},
                          {52e6, dim::pressure},
                          {1e-5, dim::time},
                          {1000.0, dim::density},
                          {13.5, dim::velocity},
                          {0.27, dim::none}}) {
    EXPECT_EQ(parse_quantity(format_quantity(value, d)).value, value);
    EXPECT_EQ(parse_quantity(format_quantity(value, d)).dimension, d);
  }
  EXPECT_EQ(si_unit(dim::velocity), "m/s");
  EXPECT_EQ(si_unit(dim::frequency), "1/s");
}

// Issue 17: a value reads back in the unit a user would write, with the fewest digits that give
// the same double: 10 us is 10 / 1e6 (not 10 * 1e-6 = 9.999999999999999e-06).
TEST(Units, PrefixesDivideAndFormatsAreShortest) {
  EXPECT_EQ(parse_quantity("10 us").value, 1e-05);
  EXPECT_EQ(parse_quantity("0.1 mm").value, 1e-04);
  EXPECT_EQ(parse_quantity("1 g/cm3").value, 1000.0);
  EXPECT_EQ(format_quantity(parse_quantity("10 us").value, dim::time), "10 us");
  EXPECT_EQ(format_quantity(parse_quantity("10.34 mm").value, dim::length), "10.34 mm");
  EXPECT_EQ(format_quantity(parse_quantity("52 MPa").value, dim::pressure), "52 MPa");
  EXPECT_EQ(format_quantity(parse_quantity("0.03 mm").value, dim::length), "0.03 mm");
  EXPECT_EQ(format_quantity(parse_quantity("101325 Pa").value, dim::pressure), "0.101325 MPa");
  EXPECT_EQ(format_quantity(parse_quantity("27.4 GPa").value, dim::pressure), "27.4 GPa");
  EXPECT_EQ(format_quantity(parse_quantity("7.6e-4 us").value, dim::time), "0.00076 us");
  EXPECT_EQ(format_quantity(parse_quantity("40 mJ").value, dim::energy), "40 mJ");
  EXPECT_EQ(format_quantity(0.0, dim::time), "0 s");
  EXPECT_EQ(format_quantity(-3e-3, dim::length), "-3 mm");
  EXPECT_EQ(format_quantity(1000.0, dim::density), "1000 kg/m3");
  for (const double v : {1e-5 / 3, 0.1 + 0.2, 6.62607015e-34, 1.7976931348623157e308, 5e-324})
    for (const Dimension d : {dim::time, dim::length, dim::pressure, dim::energy, dim::frequency})
      EXPECT_EQ(parse_quantity(format_quantity(v, d)).value, v) << format_quantity(v, d);
}
