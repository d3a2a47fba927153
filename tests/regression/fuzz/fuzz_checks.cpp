// fuzz_outcome and the message and value checks of the fuzz tests.
#include "fuzz_checks.hpp"

#include "core/error.hpp"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fmt/format.h>
#include <regex>
#include <sstream>
#include <typeinfo>

namespace shockfrac::test {

bool names_key_or_line(const std::string& message) {
  static const std::regex located(
      R"((\.(yaml|csv):[0-9]+)|(line [0-9]+)|(--set )|)"
      R"(((name|geometry|time|fluid|shock|solid|coupling|shots|output|base|set|vary|zip|plot|dir|jobs)(\.[A-Za-z_0-9]+|\[[0-9]+\])*: )|)"
      R"(((time|fluid|shock|solid|coupling|shots|output)\.[A-Za-z_]+))");
  return std::regex_search(message, located);
}

FuzzOutcome fuzz_outcome(const std::function<void()>& load,
                         const std::function<bool(const std::string&)>& located) {
  FuzzOutcome out;
  const std::clock_t start = std::clock(); // CPU time: a loaded machine does not trip the limit
  try {
    load();
  } catch (const InputError& e) {
    out.message = e.what();
    out.kind = located(out.message) ? FuzzOutcome::Kind::refused : FuzzOutcome::Kind::broken;
    if (out.kind == FuzzOutcome::Kind::broken)
      out.message = "the message does not locate the mistake: " + out.message;
  } catch (const std::exception& e) {
    out.kind = FuzzOutcome::Kind::broken;
    out.message = fmt::format("{} (not an InputError): {}", typeid(e).name(), e.what());
  } catch (...) {
    out.kind = FuzzOutcome::Kind::broken;
    out.message = "an exception that is not a std::exception";
  }
  out.seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  if (out.seconds > fuzz_time_limit && out.kind != FuzzOutcome::Kind::broken) {
    out.kind = FuzzOutcome::Kind::broken;
    out.message = fmt::format("took {:.3g} s of CPU (limit {} s); {}", out.seconds, fuzz_time_limit,
                              out.message);
  }
  return out;
}

std::string non_finite_value(const std::string& resolved_yaml) {
  std::stringstream lines(resolved_yaml);
  for (std::string line; std::getline(lines, line);) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    const std::size_t start = line.find_first_not_of(" -");
    const std::string key = line.substr(start, colon - start);
    if (key.starts_with("name") || key.starts_with("dir") || key.starts_with("trace") ||
        key.starts_with("file") || key.starts_with("fields"))
      continue; // names and paths, not numbers
    std::string value = line.substr(colon + 2);
    for (char& ch : value)
      if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
    std::stringstream tokens(value);
    for (std::string token; tokens >> token;) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() && *end == '\0' && !std::isfinite(v)) return line;
    }
  }
  return "";
}

} // namespace shockfrac::test
