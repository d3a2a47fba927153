// Unit parsing: prefixed symbols (mm, us, MPa, kg, mJ, ...), products, quotients and powers.
#include "core/units.hpp"

#include "core/error.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <optional>

namespace shockfrac::core {
namespace {

struct Unit {
  double factor;
  Dimension dimension;
};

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
    Symbol{"m", {1.0, dim::length}},     Symbol{"s", {1.0, dim::time}},
    Symbol{"g", {1e-3, {0, 1, 0}}},      Symbol{"Pa", {1.0, dim::pressure}},
    Symbol{"bar", {1e5, dim::pressure}}, Symbol{"J", {1.0, dim::energy}},
    Symbol{"N", {1.0, {1, 1, -2}}},      Symbol{"Hz", {1.0, dim::frequency}},
    Symbol{"W", {1.0, {2, 1, -3}}},      Symbol{"l", {1e-3, {3, 0, 0}}},
};

struct Prefix {
  std::string_view name;
  double factor;
};

constexpr std::array prefixes{Prefix{"G", 1e9},         Prefix{"M", 1e6},  Prefix{"k", 1e3},
                              Prefix{"c", 1e-2},        Prefix{"m", 1e-3}, Prefix{"u", 1e-6},
                              Prefix{"\xC2\xB5", 1e-6}, Prefix{"n", 1e-9}, Prefix{"p", 1e-12}};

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
        return Unit{u->factor * p.factor, u->dimension};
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
  if (symbol == "1" || (symbol.empty() && term == "1")) return {1.0, dim::none};
  auto unit = prefixed_unit(symbol);
  if (!unit) bad_unit(whole, fmt::format("unknown unit '{}'", symbol));
  return {std::pow(unit->factor, exponent), scaled(unit->dimension, exponent)};
}

Unit parse_unit(std::string_view unit_text, std::string_view whole) {
  Unit result{1.0, dim::none};
  int sign = 1;
  std::size_t pos = 0;
  while (pos < unit_text.size()) {
    std::size_t next = unit_text.find_first_of("*/.", pos);
    std::string_view term =
        unit_text.substr(pos, next == std::string_view::npos ? std::string_view::npos : next - pos);
    if (term.empty()) bad_unit(whole, "empty unit factor");
    Unit f = parse_factor(term, whole);
    result.factor *= sign > 0 ? f.factor : 1.0 / f.factor;
    result.dimension = result.dimension + scaled(f.dimension, sign);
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
  return {number * unit.factor, unit.dimension};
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

std::string format_quantity(double si_value, Dimension d) {
  std::string unit = si_unit(d);
  return unit.empty() ? fmt::format("{}", si_value) : fmt::format("{} {}", si_value, unit);
}

} // namespace shockfrac::core
