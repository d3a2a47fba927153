// Physical quantities with units: "10.34 mm", "52 MPa", "1000 kg/m3" -> SI values, with the
// dimension checked against what a key expects. Everything inside shockfrac is SI.
#pragma once

#include <string>
#include <string_view>

namespace shockfrac::core {

/// Exponents of length, mass and time (SI base m, kg, s).
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
};

namespace dim {
inline constexpr Dimension none{0, 0, 0};
inline constexpr Dimension length{1, 0, 0};
inline constexpr Dimension time{0, 0, 1};
inline constexpr Dimension pressure{-1, 1, -2};
inline constexpr Dimension density{-3, 1, 0};
inline constexpr Dimension velocity{1, 0, -1};
inline constexpr Dimension energy{2, 1, -2};
inline constexpr Dimension area{2, 0, 0};
inline constexpr Dimension frequency{0, 0, -1};
inline constexpr Dimension surface_energy{0, 1, -2};
} // namespace dim

/// A value in SI units and its dimension.
struct Quantity {
  double value = 0.0;
  Dimension dimension{};
};

/// Parses "number [unit]" ("10 us", "7.6e-4us", "1000 kg/m^3", "0.27"). Throws InputError.
Quantity parse_quantity(std::string_view text);

/// Parses and checks the dimension; errors read "<key>: expected a length, got '52 MPa'".
double parse_quantity(std::string_view text, Dimension expected, std::string_view key);

/// "a length", "a pressure", ... or the exponents for an unnamed dimension.
std::string dimension_name(Dimension d);

/// The SI unit symbol of a dimension ("m", "Pa", "kg/m3", "" for none).
std::string si_unit(Dimension d);

/// A value written with its unit in the fewest digits that parse back to exactly the same
/// double: lengths in mm, times in us, pressures in MPa (GPa from 1 GPa), energies in mJ (SI for
/// large and tiny magnitudes), frequencies in Hz, kHz or MHz ("10.34 mm", "10 us", "0.1 MPa"),
/// other dimensions in SI ("1000 kg/m3").
std::string format_quantity(double si_value, Dimension d);

} // namespace shockfrac::core
