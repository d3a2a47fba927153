// The edits of mutate_yaml and mutate_csv: line, key, value, unit and syntax mutations.
#include "text_mutator.hpp"

#include <array>
#include <cstdlib>
#include <fmt/format.h>
#include <regex>
#include <sstream>
#include <string_view>
#include <vector>

namespace shockfrac::test {
namespace {

using Lines = std::vector<std::string>;

Lines split_lines(const std::string& text) {
  Lines lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join(const Lines& lines, const std::string& end = "\n") {
  std::string text;
  for (const auto& line : lines) text += line + end;
  return text;
}

std::size_t below(std::mt19937_64& rng, std::size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

template <class List>
const auto& pick(std::mt19937_64& rng, const List& list) {
  return list[below(rng, std::size(list))];
}

// Values of the wrong type, size, sign or unit, non-finite numbers, unicode and broken syntax.
constexpr std::array<std::string_view, 78> bad_values{"-1",
                                                      "0",
                                                      "-0",
                                                      "1e308",
                                                      "-1e308",
                                                      "1e400",
                                                      "-1e400",
                                                      "1e-320",
                                                      "nan",
                                                      ".nan",
                                                      "NaN",
                                                      ".inf",
                                                      "-.inf",
                                                      "inf",
                                                      "infinity",
                                                      "1e999 mm",
                                                      "nan mm",
                                                      "inf us",
                                                      "-inf MPa",
                                                      ".nan us",
                                                      "9223372036854775808",
                                                      "2147483648",
                                                      "-2147483649",
                                                      "3.5",
                                                      "1e9",
                                                      "1e15",
                                                      "0x10",
                                                      "1_000",
                                                      "1e",
                                                      "--1",
                                                      "+-3",
                                                      "[1, 2, 3]",
                                                      "[]",
                                                      "{}",
                                                      "{a: 1}",
                                                      "~",
                                                      "null",
                                                      "\"\"",
                                                      "''",
                                                      "true",
                                                      "yes",
                                                      "abc",
                                                      "10 furlongs",
                                                      "10 mm mm",
                                                      "5 kg",
                                                      "3 us",
                                                      "2 MPa",
                                                      "1 mm",
                                                      "0.5 GPa",
                                                      "1000 kg/m3",
                                                      "10 \xC2\xB5s",
                                                      "10 \xC2\xB5m",
                                                      "\xE6\x97\xA5\xE6\x9C\xAC",
                                                      "\xF0\x9F\x92\xA5",
                                                      "1\xC2\xA0mm",
                                                      "\xFF\xFE",
                                                      "\xC3\xA9",
                                                      "*alias",
                                                      "&anchor 1",
                                                      "!!binary AAAA",
                                                      "!!float 1",
                                                      "|",
                                                      ">",
                                                      "'unterminated",
                                                      "\"unterminated",
                                                      "[1, 2",
                                                      "{a: 1",
                                                      "1e-9 s",
                                                      "1 ms",
                                                      "12:30",
                                                      "0o17",
                                                      ".5",
                                                      "5.",
                                                      "1e+3 mm",
                                                      "-1e-300 mm",
                                                      "4.9e-324",
                                                      "1e-30 us",
                                                      "2e6"};

constexpr std::array<std::string_view, 22> units{
    "mm",        "m",       "um",  "us",    "ns",     "s",   "MPa",  "GPa",
    "Pa",        "kPa",     "bar", "kg/m3", "kg/m^3", "m/s", "J/m2", "mJ",
    "\xC2\xB5s", "furlong", "",    "mm/us", "MPa mm", "1/s"};

constexpr std::array<std::string_view, 14> unicode{
    "\xC3\xA9",         "\xC2\xB5", "\xE6\x97\xA5\xE6\x9C\xAC\xE8\xAA\x9E",
    "\xF0\x9F\x92\xA5", "\xC2\xA0", "\xE2\x80\x8B",
    "\xEF\xBB\xBF",     "\xFF",     "\xC3",
    "\xE2\x88\x92",     "\t",       "\r",
    "\xEF\xBC\x91",     "\xCC\x81"};

constexpr std::array<std::string_view, 17> syntax{":", "[", "]", "{", "}", "\"", "'",  "&", "*",
                                                  "!", "|", ">", "%", "@", "`",  "- ", "#"};

const std::regex& value_pattern() { // "key: value" up to a comma, brace, bracket or comment
  static const std::regex r(R"(([A-Za-z_][A-Za-z_0-9]*): +([^,{}\[\]#]*[^,{}\[\]# ]))");
  return r;
}
const std::regex& number_pattern() {
  static const std::regex r(R"(-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?)");
  return r;
}
const std::regex& unit_pattern() { // a number and its unit
  static const std::regex r(R"([0-9.] *([A-Za-z][A-Za-z0-9/^]*))");
  return r;
}
const std::regex& key_pattern() {
  static const std::regex r(R"(([A-Za-z_][A-Za-z_0-9]*):)");
  return r;
}

// The positions of one of the matches of `pattern` (group `group`) in `line`, or none.
bool pick_match(const std::string& line, const std::regex& pattern, int group, std::mt19937_64& rng,
                std::size_t& at, std::size_t& length) {
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (auto it = std::sregex_iterator(line.begin(), line.end(), pattern);
       it != std::sregex_iterator(); ++it)
    found.emplace_back(it->position(group), it->length(group));
  if (found.empty()) return false;
  std::tie(at, length) = pick(rng, found);
  return true;
}

// A line index that matches `pattern`, trying a few random lines; -1 when none did.
long line_with(const Lines& lines, const std::regex& pattern, std::mt19937_64& rng) {
  for (int attempt = 0; attempt < 12 && !lines.empty(); ++attempt) {
    const std::size_t i = below(rng, lines.size());
    if (std::regex_search(lines[i], pattern)) return static_cast<long>(i);
  }
  return -1;
}

std::string typo(std::string key, std::mt19937_64& rng) {
  const std::size_t at = below(rng, key.size() + 1);
  switch (below(rng, 5)) {
  case 0:
    return key.insert(at, 1, static_cast<char>('a' + below(rng, 26)));
  case 1:
    return key.empty() ? key : key.erase(std::min(at, key.size() - 1), 1);
  case 2:
    for (auto& ch : key) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return key;
  case 3:
    return key.insert(at, pick(rng, unicode));
  default:
    return key + "_" + key;
  }
}

// One edit of a YAML file; appends its description to `edits`.
void edit_yaml(Lines& lines, std::mt19937_64& rng, std::string& edits) {
  if (lines.empty()) lines.push_back("");
  const std::size_t i = below(rng, lines.size());
  std::string& line = lines[i];
  std::size_t at = 0, length = 0;
  switch (below(rng, 14)) {
  case 0:
    edits += fmt::format("deleted line {}\n", i + 1);
    lines.erase(lines.begin() + static_cast<long>(i));
    return;
  case 1:
    edits += fmt::format("duplicated line {}\n", i + 1);
    lines.insert(lines.begin() + static_cast<long>(i), line);
    return;
  case 2: { // the same key twice, with another value
    const long k = line_with(lines, value_pattern(), rng);
    if (k < 0) return;
    std::string copy = lines[k];
    if (!pick_match(copy, value_pattern(), 2, rng, at, length)) return;
    copy.replace(at, length, pick(rng, bad_values));
    edits += fmt::format("duplicated line {} as '{}'\n", k + 1, copy);
    lines.insert(lines.begin() + k + 1, copy);
    return;
  }
  case 3: { // a value replaced
    const long k = line_with(lines, value_pattern(), rng);
    if (k < 0 || !pick_match(lines[k], value_pattern(), 2, rng, at, length)) return;
    lines[k].replace(at, length, pick(rng, bad_values));
    edits += fmt::format("value on line {}: '{}'\n", k + 1, lines[k]);
    return;
  }
  case 4: { // a unit replaced
    const long k = line_with(lines, unit_pattern(), rng);
    if (k < 0 || !pick_match(lines[k], unit_pattern(), 1, rng, at, length)) return;
    lines[k].replace(at, length, pick(rng, units));
    edits += fmt::format("unit on line {}: '{}'\n", k + 1, lines[k]);
    return;
  }
  case 5: { // a number replaced
    const long k = line_with(lines, number_pattern(), rng);
    if (k < 0 || !pick_match(lines[k], number_pattern(), 0, rng, at, length)) return;
    lines[k].replace(at, length, pick(rng, bad_values));
    edits += fmt::format("number on line {}: '{}'\n", k + 1, lines[k]);
    return;
  }
  case 6: { // a key renamed
    const long k = line_with(lines, key_pattern(), rng);
    if (k < 0 || !pick_match(lines[k], key_pattern(), 1, rng, at, length)) return;
    lines[k].replace(at, length, typo(lines[k].substr(at, length), rng));
    edits += fmt::format("key on line {}: '{}'\n", k + 1, lines[k]);
    return;
  }
  case 7:
    line.insert(below(rng, line.size() + 1), pick(rng, syntax));
    edits += fmt::format("syntax on line {}: '{}'\n", i + 1, line);
    return;
  case 8: { // indentation
    const std::size_t indent = line.find_first_not_of(' ');
    if (below(rng, 2) == 0 && indent != std::string::npos && indent > 0)
      line.erase(0, 1 + below(rng, indent));
    else
      line.insert(0, below(rng, 3) == 0 ? std::string("\t") : std::string(1 + below(rng, 4), ' '));
    edits += fmt::format("indentation of line {}: '{}'\n", i + 1, line);
    return;
  }
  case 9: { // the file cut
    std::string text = join(lines);
    text.resize(below(rng, text.size() + 1));
    lines = split_lines(text);
    edits += fmt::format("cut after {} characters\n", text.size());
    return;
  }
  case 10:
    line.insert(below(rng, line.size() + 1), pick(rng, unicode));
    edits += fmt::format("unicode on line {}: '{}'\n", i + 1, line);
    return;
  case 11: { // an unknown key at this line's indentation
    const std::size_t indent = std::min(line.find_first_not_of(' '), line.size());
    lines.insert(lines.begin() + static_cast<long>(i), std::string(indent, ' ') +
                                                           typo("extra", rng) + ": " +
                                                           std::string(pick(rng, bad_values)));
    edits += fmt::format("key inserted at line {}: '{}'\n", i + 1, lines[i]);
    return;
  }
  case 12: { // a line moved
    const std::string moved = line;
    lines.erase(lines.begin() + static_cast<long>(i));
    const std::size_t to = below(rng, lines.size() + 1);
    lines.insert(lines.begin() + static_cast<long>(to), moved);
    edits += fmt::format("line {} moved to {}\n", i + 1, to + 1);
    return;
  }
  default: { // a value wrapped in a list or a block
    const long k = line_with(lines, value_pattern(), rng);
    if (k < 0 || !pick_match(lines[k], value_pattern(), 2, rng, at, length)) return;
    const std::string value = lines[k].substr(at, length);
    lines[k].replace(at, length,
                     below(rng, 2) ? "[" + value + ", " + value + "]" : "{value: " + value + "}");
    edits += fmt::format("value on line {} wrapped: '{}'\n", k + 1, lines[k]);
    return;
  }
  }
}

constexpr std::array<std::string_view, 22> bad_numbers{"nan",
                                                       "NaN",
                                                       "inf",
                                                       "-inf",
                                                       "1e400",
                                                       "-1e400",
                                                       "1e308",
                                                       "-1e308",
                                                       "",
                                                       " ",
                                                       "1.2.3",
                                                       "0x1p3",
                                                       "1e-400",
                                                       "4.9e-324",
                                                       "1,5",
                                                       "\xEF\xBC\x91\xEF\xBC\x92",
                                                       "\xE2\x88\x92"
                                                       "1",
                                                       "1e",
                                                       "+",
                                                       "-",
                                                       "1 000",
                                                       "1e18"};

constexpr std::array<std::string_view, 16> headers{"t,p",
                                                   "time_us,pressure_MPa",
                                                   "time_furlong,pressure_MPa",
                                                   "t [us], p [MPa",
                                                   "t (s) , p (Pa)",
                                                   "t [\xC2\xB5s], p [MPa]",
                                                   "",
                                                   "time_us;pressure_MPa",
                                                   "time_us,pressure_MPa,x",
                                                   "time_ns,pressure_bar",
                                                   "time_US,pressure_mpa",
                                                   "t [], p []",
                                                   "time_,pressure_",
                                                   "t(ms),p(kPa)",
                                                   "\xEF\xBB\xBFtime_us,pressure_MPa",
                                                   "time_us , pressure_MPa "};

constexpr std::array<std::string_view, 14> garbage{
    "abc", ",",    ",,",           "1,2,3",    "\t",      "# a comment", "time_us,pressure_MPa",
    "1;2", "1\t2", "\xFF\xFE\xFD", "\xC2\xA0", "nan,nan", "0,0",         "1e400,1"};

// One edit of a trace CSV; appends its description to `edits`.
void edit_csv(Lines& lines, std::mt19937_64& rng, std::string& edits) {
  if (lines.empty()) lines.push_back("");
  const std::size_t i = below(rng, lines.size());
  std::string& line = lines[i];
  std::size_t at = 0, length = 0;
  switch (below(rng, 13)) {
  case 0:
  case 1: { // a number replaced
    if (!pick_match(line, number_pattern(), 0, rng, at, length)) return;
    line.replace(at, length, pick(rng, bad_numbers));
    edits += fmt::format("number on line {}: '{}'\n", i + 1, line);
    return;
  }
  case 2: { // the header replaced
    for (auto& l : lines)
      if (!l.empty() && l[0] != '#') {
        l = pick(rng, headers);
        edits += fmt::format("header: '{}'\n", l);
        return;
      }
    return;
  }
  case 3: { // a unit replaced
    if (!pick_match(line, std::regex("[_\\[(]([A-Za-z]+)"), 1, rng, at, length)) return;
    line.replace(at, length, pick(rng, units));
    edits += fmt::format("unit on line {}: '{}'\n", i + 1, line);
    return;
  }
  case 4:
    edits += fmt::format("deleted line {}\n", i + 1);
    lines.erase(lines.begin() + static_cast<long>(i));
    return;
  case 5:
    edits += fmt::format("duplicated line {}\n", i + 1);
    lines.insert(lines.begin() + static_cast<long>(i), line);
    return;
  case 6: {
    const std::size_t j = below(rng, lines.size());
    std::swap(lines[i], lines[j]);
    edits += fmt::format("swapped lines {} and {}\n", i + 1, j + 1);
    return;
  }
  case 7: {
    std::string text = join(lines);
    text.resize(below(rng, text.size() + 1));
    lines = split_lines(text);
    edits += fmt::format("cut after {} characters\n", text.size());
    return;
  }
  case 8:
    lines.insert(lines.begin() + static_cast<long>(i), std::string(pick(rng, garbage)));
    edits += fmt::format("line inserted at {}: '{}'\n", i + 1, lines[i]);
    return;
  case 9:
    for (auto& l : lines) l += "\r";
    edits += "CRLF line ends\n";
    return;
  case 10:
    lines.front().insert(0, "\xEF\xBB\xBF");
    edits += "byte-order mark\n";
    return;
  case 11: { // keep only the first few lines
    lines.resize(std::min(lines.size(), below(rng, 5)));
    edits += fmt::format("kept {} lines\n", lines.size());
    return;
  }
  default: {
    const auto comma = line.find(',');
    if (comma == std::string::npos) return;
    line[comma] = below(rng, 2) ? ';' : '\t';
    edits += fmt::format("separator on line {}: '{}'\n", i + 1, line);
    return;
  }
  }
}

} // namespace

Mutant mutate_yaml(const std::string& text, std::mt19937_64& rng) {
  Lines lines = split_lines(text);
  Mutant m;
  for (std::size_t n = 1 + below(rng, 3); n-- > 0;) edit_yaml(lines, rng, m.edits);
  m.text = join(lines);
  return m;
}

Mutant mutate_csv(const std::string& text, std::mt19937_64& rng) {
  Lines lines = split_lines(text);
  Mutant m;
  for (std::size_t n = 1 + below(rng, 3); n-- > 0;) edit_csv(lines, rng, m.edits);
  m.text = join(lines);
  return m;
}

std::mt19937_64 fuzz_rng(std::uint64_t file_index, std::uint64_t index) {
  std::seed_seq seed{std::uint32_t(20261217), std::uint32_t(file_index), std::uint32_t(index)};
  return std::mt19937_64(seed);
}

int fuzz_count(int base) {
  const char* scale = std::getenv("SHOCKFRAC_FUZZ_SCALE");
  return scale ? base * std::max(1, std::atoi(scale)) : base;
}

} // namespace shockfrac::test
