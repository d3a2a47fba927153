// Measured pressure traces (physics.md 2.3): the CSV reader (the only file I/O of the module).
//
// Format: one sample per line, "time,pressure" (comma-separated, spaces allowed). Blank lines and
// lines starting with '#' are skipped. Units are required: a header line names them per column
// ("time_us,pressure_MPa", "t [s], p [Pa]", "t (ns), p (bar)"), or the caller gives them for a
// column whose header names none (the case's time_unit / pressure_unit); a header and a caller
// that disagree are refused. Time units: s, ms, us, ns; pressure units: Pa, kPa, MPa, bar.
// Times must increase strictly and span at most 1 s; at least 2 samples. Samples are returned in SI units as read.
#pragma once

#include <string>
#include <vector>

namespace shockfrac::waveform {

struct TraceSamples {
  std::vector<double> t; // s
  std::vector<double> p; // Pa (gauge)
};

/// Units for columns whose header names none ("" = not given: such a column is refused).
struct TraceUnits {
  std::string time;     // "s" | "ms" | "us" | "ns"
  std::string pressure; // "Pa" | "kPa" | "MPa" | "bar"
};

/// Reads a trace CSV. Throws InputError naming the file and line (bad row, non-increasing time,
/// unknown unit) or the file (cannot open, no units, conflicting units, fewer than 2 samples).
TraceSamples read_trace_csv(const std::string& path, const TraceUnits& units = {});

/// The factor to SI of a time ("us" -> 1e-6) or pressure ("MPa" -> 1e6) unit; throws InputError.
double time_unit_factor(const std::string& unit);
double pressure_unit_factor(const std::string& unit);

} // namespace shockfrac::waveform
