// Unit parsing: prefixed symbols (mm, us, MPa, kg, mJ, ...), products, quotients and powers.
#include "core/units.hpp"

#include "core/error.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <optional>
#include <span>

namespace shockfrac::core {
namespace {

// SI value = number * times / per, with times and per exact powers of ten (one of them 1):
// 10 us is 10 / 1e6 = 1e-05 s exactly rounded, where 10 * 1e-6 gives 9.999999999999999e-06.
struct Unit {
  double times = 1.0, per = 1.0;
  Dimension dimension;
};

Unit normalized(double times, double per, Dimension d) {
  return times >= per ? Unit{times / per, 1.0, d} : Unit{1.0, per / times, d};
}

Dimension operator+(Dimension a, Dimension b) {
  return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}
Dimension scaled(Dimension a, int k) {
  return {a.length * k, a.mass * k, a.time * k};
}

struct Symbol {
  std::string_view name;
  Unit unit;
};

constexpr std::array base_symbols{
    Symbol{"m", {1.0, 1.0, dim::length}},     Symbol{"s", {1.0, 1.0, dim::time}},
    Symbol{"g", {1.0, 1e3, {0, 1, 0}}},       Symbol{"Pa", {1.0, 1.0, dim::pressure}},
    Symbol{"bar", {1e5, 1.0, dim::pressure}}, Symbol{"J", {1.0, 1.0, dim::energy}},
    Symbol{"N", {1.0, 1.0, {1, 1, -2}}},      Symbol{"Hz", {1.0, 1.0, dim::frequency}},
    Symbol{"W", {1.0, 1.0, {2, 1, -3}}},      Symbol{"l", {1.0, 1e3, {3, 0, 0}}},
    Symbol{"min", {60.0, 1.0, dim::time}},    Symbol{"h", {3600.0, 1.0, dim::time}},
};

struct Prefix {
  std::string_view name;
  double times, per;
};

constexpr std::array prefixes{
    Prefix{"G", 1e9, 1.0},        Prefix{"M", 1e6, 1.0}, Prefix{"k", 1e3, 1.0},
    Prefix{"c", 1.0, 1e2},        Prefix{"m", 1.0, 1e3}, Prefix{"u", 1.0, 1e6},
    Prefix{"\xC2\xB5", 1.0, 1e6}, Prefix{"n", 1.0, 1e9}, Prefix{"p", 1.0, 1e12}};

std::optional<Unit> base_unit(std::string_view symbol) {
  for (const auto& s : base_symbols)
    if (s.name == symbol) return s.unit;
  return std::nullopt;
}

std::optional<Unit> prefixed_unit(std::string_view symbol) {
  if (auto u = base_unit(symbol)) return u;
  for (const auto& p : prefixes) {
    if (symbol.size() > p.name.size() && symbol.starts_with(p.name)) {
      if (auto u = base_unit(symbol.substr(p.name.size())))
        return normalized(u->times * p.times, u->per * p.per, u->dimension);
    }
  }
  return std::nullopt;
}

[[noreturn]] void bad_unit(std::string_view text, std::string_view why) {
  throw InputError(fmt::format("cannot read '{}' as a quantity: {}", text, why));
}

// One factor such as "m3", "m^-3", "kg", "us".
Unit parse_factor(std::string_view term, std::string_view whole) {
  std::size_t end = term.size();
  while (end > 0 && (std::isdigit(static_cast<unsigned char>(term[end - 1])) ||
                     term[end - 1] == '-' || term[end - 1] == '^'))
    --end;
  std::string_view symbol = term.substr(0, end);
  std::string_view power = term.substr(end);
  if (power.starts_with('^')) power.remove_prefix(1);
  int exponent = 1;
  if (!power.empty()) {
    auto [ptr, ec] = std::from_chars(power.data(), power.data() + power.size(), exponent);
    if (ec != std::errc{} || ptr != power.data() + power.size()) bad_unit(whole, "bad exponent");
  }
  if (symbol == "1" || (symbol.empty() && term == "1")) return {1.0, 1.0, dim::none};
  auto unit = prefixed_unit(symbol);
  if (!unit) bad_unit(whole, fmt::format("unknown unit '{}'", symbol));
  const double times = std::pow(unit->times, std::abs(exponent));
  const double per = std::pow(unit->per, std::abs(exponent));
  return exponent >= 0 ? normalized(times, per, scaled(unit->dimension, exponent))
                       : normalized(per, times, scaled(unit->dimension, exponent));
}

Unit parse_unit(std::string_view unit_text, std::string_view whole) {
  Unit result{1.0, 1.0, dim::none};
  int sign = 1;
  std::size_t pos = 0;
  while (pos < unit_text.size()) {
    std::size_t next = unit_text.find_first_of("*/.", pos);
    std::string_view term =
        unit_text.substr(pos, next == std::string_view::npos ? std::string_view::npos : next - pos);
    if (term.empty()) bad_unit(whole, "empty unit factor");
    Unit f = parse_factor(term, whole);
    result = sign > 0 ? normalized(result.times * f.times, result.per * f.per,
                                   result.dimension + f.dimension)
                      : normalized(result.times * f.per, result.per * f.times,
                                   result.dimension + scaled(f.dimension, -1));
    if (next == std::string_view::npos) break;
    if (unit_text[next] == '/') {
      if (sign < 0) bad_unit(whole, "more than one '/'");
      sign = -1;
    }
    pos = next + 1;
  }
  return result;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

} // namespace

Quantity parse_quantity(std::string_view text) {
  std::string_view s = trim(text);
  if (s.empty()) bad_unit(text, "empty value");
  double number = 0.0;
  const char* first = s.data();
  if (*first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), number);
  if (ec != std::errc{}) bad_unit(text, "no number at the start");
  if (!std::isfinite(number)) bad_unit(text, "not a finite number");
  std::string_view unit_text = trim(std::string_view(ptr, s.data() + s.size() - ptr));
  if (unit_text.empty()) return {number, dim::none};
  if (unit_text.find(' ') != std::string_view::npos) bad_unit(text, "spaces inside the unit");
  Unit unit = parse_unit(unit_text, text);
  const double value = unit.per == 1.0 ? number * unit.times : number / unit.per;
  if (!std::isfinite(value)) bad_unit(text, "not a finite number in SI units");
  return {value, unit.dimension};
}

double parse_quantity(std::string_view text, Dimension expected, std::string_view key) {
  Quantity q;
  try {
    q = parse_quantity(text);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: expected {}, {}", key, dimension_name(expected), e.what()));
  }
  if (q.dimension != expected)
    throw InputError(fmt::format("{}: expected {}, got '{}' ({})", key, dimension_name(expected),
                                 trim(text), dimension_name(q.dimension)));
  return q.value;
}

std::string dimension_name(Dimension d) {
  struct Named {
    Dimension d;
    const char* name;
  };
  static constexpr std::array names{
      Named{dim::none, "a plain number"},   Named{dim::length, "a length"},
      Named{dim::time, "a time"},           Named{dim::pressure, "a pressure"},
      Named{dim::density, "a density"},     Named{dim::velocity, "a velocity"},
      Named{dim::energy, "an energy"},      Named{dim::area, "an area"},
      Named{dim::frequency, "a frequency"}, Named{dim::surface_energy, "an energy per area"},
  };
  for (const auto& n : names)
    if (n.d == d) return n.name;
  return fmt::format("a quantity of dimension m^{} kg^{} s^{}", d.length, d.mass, d.time);
}

std::string si_unit(Dimension d) {
  if (d == dim::none) return "";
  if (d == dim::pressure) return "Pa";
  if (d == dim::energy) return "J";
  if (d == dim::density) return "kg/m3";
  if (d == dim::surface_energy) return "J/m2";
  std::string num, den;
  auto put = [&](std::string_view symbol, int e) {
    if (e == 0) return;
    std::string& side = e > 0 ? num : den;
    if (!side.empty()) side += '*';
    side += symbol;
    if (std::abs(e) != 1) side += std::to_string(std::abs(e));
  };
  put("kg", d.mass);
  put("m", d.length);
  put("s", d.time);
  if (den.empty()) return num;
  return fmt::format("{}/{}", num.empty() ? "1" : num, den);
}

namespace {

// Shortest decimal text that reads back to v (std::to_chars without a precision).
std::string shortest(double v) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
  return std::string(text.data(), end);
}

struct Scaled {
  std::string_view unit;
  double times, per; // SI value = number * times / per
  double from;       // SI magnitude from which this unit is used
};

// The units of the case reference (mm, us, MPa or GPa, mJ), largest first: the first whose
// `from` the magnitude reaches is used ("0.03 mm", "10 us", "0.1 MPa", "27.4 GPa").
std::span<const Scaled> display_units(Dimension d) {
  static constexpr std::array time{Scaled{"s", 1, 1, 0.1}, Scaled{"us", 1, 1e6, 1e-10},
                                   Scaled{"ns", 1, 1e9, 0}};
  static constexpr std::array length{Scaled{"m", 1, 1, 1}, Scaled{"mm", 1, 1e3, 1e-7},
                                     Scaled{"um", 1, 1e6, 0}};
  static constexpr std::array pressure{Scaled{"GPa", 1e9, 1, 1e9}, Scaled{"MPa", 1e6, 1, 1e3},
                                       Scaled{"Pa", 1, 1, 0}};
  static constexpr std::array energy{Scaled{"J", 1, 1, 1}, Scaled{"mJ", 1, 1e3, 1e-6},
                                     Scaled{"uJ", 1, 1e6, 0}};
  static constexpr std::array frequency{Scaled{"MHz", 1e6, 1, 1e6}, Scaled{"kHz", 1e3, 1, 1e3},
                                        Scaled{"Hz", 1, 1, 0}};
  if (d == dim::time) return time;
  if (d == dim::length) return length;
  if (d == dim::pressure) return pressure;
  if (d == dim::energy) return energy;
  if (d == dim::frequency) return frequency;
  return {};
}

// The fewest digits of v in `unit` that parse back to v exactly, or "" if none does.
std::string round_trip_in(double v, const Scaled& unit) {
  const double x = unit.per == 1.0 ? v / unit.times : v * unit.per;
  if (!std::isfinite(x) || x == 0.0) return "";
  for (int digits = 1; digits <= 17; ++digits) {
    const std::string text = fmt::format(
        "{} {}", shortest(std::strtod(fmt::format("{:.{}g}", x, digits).c_str(), nullptr)),
        unit.unit);
    try {
      if (parse_quantity(text).value == v) return text;
    } catch (const InputError&) {
      return ""; // out of the parser's range in this unit
    }
  }
  return "";
}

} // namespace

std::string format_quantity(double si_value, Dimension d) {
  const auto units = display_units(d);
  if (std::isfinite(si_value) && si_value != 0.0 && !units.empty()) {
    std::size_t pick = units.size() - 1;
    for (std::size_t i = 0; i < units.size(); ++i)
      if (std::abs(si_value) >= units[i].from * (1 - 1e-12)) {
        pick = i;
        break;
      }
    if (std::string text = round_trip_in(si_value, units[pick]); !text.empty()) return text;
  }
  const std::string unit = si_unit(d);
  return unit.empty() ? shortest(si_value) : fmt::format("{} {}", shortest(si_value), unit);
}

} // namespace shockfrac::core
