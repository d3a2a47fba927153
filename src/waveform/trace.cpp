// Trace CSV reader (see trace.hpp for the format).
#include "waveform/trace.hpp"

#include "core/error.hpp"

#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <optional>
#include <span>
#include <string_view>
#include <utility>

namespace shockfrac::waveform {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::optional<double> to_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc{} || ptr != s.data() + s.size() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

// The unit of a header column: "time_us" -> "us", "t [s]" -> "s", "p (MPa)" -> "MPa", "t" -> "".
std::string column_unit(std::string_view name) {
  name = trim(name);
  if (!name.empty() && (name.back() == ']' || name.back() == ')')) {
    const char open = name.back() == ']' ? '[' : '(';
    const auto pos = name.rfind(open);
    if (pos != std::string_view::npos)
      return std::string(trim(name.substr(pos + 1, name.size() - pos - 2)));
  }
  const auto pos = name.rfind('_');
  if (pos != std::string_view::npos) return std::string(name.substr(pos + 1));
  return {};
}

double lookup(const std::string& unit, std::span<const std::pair<std::string_view, double>> table,
              std::string_view what) {
  for (const auto& [name, factor] : table)
    if (unit == name) return factor;
  std::string known;
  for (const auto& [name, factor] : table) known += (known.empty() ? "" : ", ") + std::string(name);
  throw InputError(fmt::format("unknown {} unit '{}' (expected one of {})", what, unit, known));
}

std::pair<std::string_view, std::string_view> split_row(std::string_view line, bool& ok) {
  const auto comma = line.find(',');
  ok = comma != std::string_view::npos && line.find(',', comma + 1) == std::string_view::npos;
  if (!ok) return {};
  return {line.substr(0, comma), line.substr(comma + 1)};
}

constexpr std::string_view accepted_unit_forms =
    "name the units in a header line ('time_us,pressure_MPa', 't [s], p [Pa]' or 't (ns), p "
    "(bar)'), or give them with the waveform keys time_unit and pressure_unit (command line: "
    "--time-unit, --pressure-unit); time units: s, ms, us, ns; pressure units: Pa, kPa, MPa, bar";

// The unit of one column: the header's, else the caller's; both given must agree, and one must be.
std::string column_or_given(const std::string& header, const std::string& given,
                            std::string_view what) {
  if (!header.empty() && !given.empty() && header != given)
    throw InputError(fmt::format("the header gives the {0} unit '{1}' but the case (or the command "
                                 "line) says '{2}': remove one of them",
                                 what, header, given));
  if (!header.empty()) return header;
  if (!given.empty()) return given;
  throw InputError(fmt::format("no {} unit: {}", what, accepted_unit_forms));
}

} // namespace

double time_unit_factor(const std::string& unit) {
  static constexpr std::array<std::pair<std::string_view, double>, 5> table{
      {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"\xC2\xB5s", 1e-6}, {"ns", 1e-9}}};
  return lookup(unit, table, "time");
}

double pressure_unit_factor(const std::string& unit) {
  static constexpr std::array<std::pair<std::string_view, double>, 4> table{
      {{"Pa", 1.0}, {"kPa", 1e3}, {"MPa", 1e6}, {"bar", 1e5}}};
  return lookup(unit, table, "pressure");
}

constexpr double longest_trace_span = 1.0; // s

TraceSamples read_trace_csv(const std::string& path, const TraceUnits& units) {
  std::ifstream in(path);
  // The case checked that the file exists: one that cannot be opened now vanished or is
  // unreadable, the machine's fault (IOError).
  if (!in)
    throw IOError(fmt::format("trace '{}': cannot open the file for reading: {}", path,
                              std::strerror(errno)));
  const auto fail = [&](int line, const std::string& why) {
    throw InputError(fmt::format("trace '{}', line {}: {}", path, line, why));
  };
  std::string header_time, header_pressure;
  TraceSamples s;
  std::string raw;
  bool first_row = true;
  int header_line = 0; // 0: no header
  double tf = 0.0, pf = 0.0;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string_view row = trim(raw);
    if (row.empty() || row.front() == '#') continue;
    bool ok = false;
    const auto [a, b] = split_row(row, ok);
    if (!ok)
      fail(line,
           fmt::format("expected two comma-separated columns (time, pressure), got '{}'", row));
    const auto t = to_number(a), p = to_number(b);
    if (first_row && !t && !p) { // header
      first_row = false;
      header_line = line;
      header_time = column_unit(a), header_pressure = column_unit(b);
      try {
        if (!header_time.empty()) time_unit_factor(header_time);
        if (!header_pressure.empty()) pressure_unit_factor(header_pressure);
      } catch (const InputError& e) {
        fail(line, e.what());
      }
      continue;
    }
    first_row = false;
    if (!t || !p) fail(line, fmt::format("cannot read '{}' as two numbers (time, pressure)", row));
    if (s.t.empty()) { // the units are known once the header (or its absence) is
      try {
        tf = time_unit_factor(column_or_given(header_time, units.time, "time"));
        pf = pressure_unit_factor(column_or_given(header_pressure, units.pressure, "pressure"));
      } catch (const InputError& e) { // at the header, or at the first sample without one
        fail(header_line > 0 ? header_line : line, e.what());
      }
    }
    const double ts = *t * tf, ps = *p * pf;
    if (!std::isfinite(ts) || !std::isfinite(ps))
      fail(line, fmt::format("'{}' is out of range once converted to s and Pa", row));
    if (!s.t.empty() && !(ts - s.t.front() <= longest_trace_span))
      fail(line,
           fmt::format("time {:.6g} s is {:.6g} s after the first sample: a trace spans at "
                       "most {} s (shock-wave records span microseconds; check the time unit)",
                       ts, ts - s.t.front(), longest_trace_span));
    if (!s.t.empty() && !(ts > s.t.back()))
      fail(line, fmt::format("time {} s does not increase (previous {} s)", ts, s.t.back()));
    s.t.push_back(ts);
    s.p.push_back(ps);
  }
  if (in.bad())
    throw IOError(
        fmt::format("trace '{}': reading the file failed: {}", path, std::strerror(errno)));
  if (s.t.size() < 2)
    throw InputError(
        fmt::format("trace '{}': expected at least 2 samples, got {}", path, s.t.size()));
  return s;
}

} // namespace shockfrac::waveform
