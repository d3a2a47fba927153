// MapReader: typed, located reads of a YAML map (see case_reader.hpp).
#include "io/case_reader.hpp"

#include "core/error.hpp"
#include "io/case.hpp"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <sstream>

namespace shockfrac::io::detail {

MapReader::MapReader(YAML::Node node, std::string path, std::shared_ptr<const std::string> source,
                     std::shared_ptr<const std::vector<std::string>> overrides)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)),
      overrides_(std::move(overrides)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) fail("", "expected a block of keys (a map)");
  refuse_repeated_keys();
}

bool is_file(const std::string& path) {
  std::error_code ec; // a name too long or not allowed is no file either
  return std::filesystem::is_regular_file(path, ec);
}

std::string shown_as_root(const YAML::Node& root) {
  if (root.IsSequence()) return "a list";
  std::string text = root.IsScalar() ? root.Scalar() : "";
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return fmt::format("the single value '{}'", text);
}

void MapReader::refuse_repeated_keys() const {
  // yaml-cpp keeps both entries of a repeated key and finds the first: refuse the second.
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (const auto& item : node_) {
    if (!item.first.IsScalar()) fail("", "expected names as keys, got a list or a block");
    const std::string key = item.first.Scalar();
    for (const auto& [name, mark] : seen)
      if (name == key)
        throw InputError(fmt::format("{}: {}: the key is given twice (first on line {})",
                                     where(item.first, key), key_path(key), mark.line + 1));
    seen.emplace_back(key, item.first.Mark());
  }
}

std::string MapReader::key_path(const std::string& key) const {
  if (key.empty()) return path_.empty() ? "(top level)" : path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string MapReader::where(const YAML::Node& node, const std::string& key) const {
  // A key set (or inside a block set) by --set is named by its assignment, the last one winning.
  const std::string path = key.empty() ? path_ : key_path(key);
  if (overrides_)
    for (auto it = overrides_->rbegin(); it != overrides_->rend(); ++it) {
      const std::string set = it->substr(0, it->find('='));
      if (path == set || path.starts_with(set + ".") || path.starts_with(set + "["))
        return fmt::format("(--set {})", *it);
    }
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : node_.Mark();
  if (mark.line >= 0) return fmt::format("{}:{}", *source_, mark.line + 1);
  // A block that only a --set below it created ("a.b" for --set a.b.c=1) has no line: name that.
  if (overrides_ && !path.empty())
    for (auto it = overrides_->rbegin(); it != overrides_->rend(); ++it)
      if (it->substr(0, it->find('=')).starts_with(path + "."))
        return fmt::format("(--set {})", *it);
  return *source_; // an absent block has no position
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  // (yaml-cpp's Node::operator= assigns content, so pick the node without re-assigning one.)
  const YAML::Node value = key.empty() ? YAML::Node(YAML::NodeType::Undefined) : child(key);
  throw InputError(fmt::format("{}: {}: {}", where(value.IsDefined() ? value : node_, key),
                               key_path(key), message));
}

void MapReader::fail_at_path(const std::string& dotted, const std::string& message) const {
  // Walk down by copying handles (assigning a yaml-cpp node would assign its content).
  std::vector<YAML::Node> chain{node_};
  std::stringstream parts(dotted);
  for (std::string key; std::getline(parts, key, '.');) {
    const YAML::Node& parent = chain.back();
    if (!parent.IsMap()) break;
    const YAML::Node next = parent[key];
    if (!next.IsDefined()) break;
    chain.push_back(next);
  }
  throw InputError(
      fmt::format("{}: {}: {}", where(chain.back(), dotted), key_path(dotted), message));
}

// yaml-cpp's non-const operator[] inserts missing keys: every lookup goes through this.
YAML::Node MapReader::child(const std::string& key) const {
  const YAML::Node& map = node_;
  if (!map || !map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return map[key];
}

bool MapReader::has(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  const YAML::Node value = child(key);
  return value.IsDefined() && !value.IsNull();
}

bool MapReader::is_map(const std::string& key) {
  return has(key) && child(key).IsMap();
}

MapReader MapReader::map(const std::string& key) {
  return MapReader(has(key) ? child(key) : YAML::Node(), key_path(key), source_, overrides_);
}

std::vector<MapReader> MapReader::list_of_maps(const std::string& key) {
  std::vector<MapReader> items;
  if (!has(key)) return items;
  YAML::Node list = child(key);
  if (!list.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i)
    items.emplace_back(list[i], fmt::format("{}[{}]", key_path(key), i), source_, overrides_);
  return items;
}

YAML::Node MapReader::scalar(const std::string& key) {
  if (!has(key)) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node value = child(key);
  if (!value.IsScalar()) fail(key, "expected a single value, got a list or a block");
  return value;
}

double MapReader::quantity(const std::string& key, core::Dimension d, double fallback) {
  YAML::Node value = scalar(key);
  if (!value.IsDefined()) return fallback;
  try {
    return core::parse_quantity(value.Scalar(), d, key_path(key));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where(value, key), e.what()));
  }
}

double MapReader::number(const std::string& key, double fallback) {
  return quantity(key, core::dim::none, fallback);
}

int MapReader::integer(const std::string& key, int fallback) {
  const double value = number(key, fallback);
  if (value != static_cast<double>(static_cast<int>(value)))
    fail(key, fmt::format("expected a whole number, got {}", value));
  return static_cast<int>(value);
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  YAML::Node value = scalar(key);
  if (!value.IsDefined()) return fallback;
  const std::string& s = value.Scalar();
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail(key, fmt::format("expected true or false, got '{}'", s));
}

std::string MapReader::text(const std::string& key, const std::string& fallback) {
  YAML::Node value = scalar(key);
  return value.IsDefined() ? value.Scalar() : fallback;
}

std::vector<double> MapReader::quantities(const std::string& key, core::Dimension d,
                                          const std::vector<double>& fallback) {
  if (!has(key)) return fallback;
  YAML::Node list = child(key);
  if (list.IsScalar()) {
    return {quantity(key, d, 0.0)};
  }
  if (!list.IsSequence()) fail(key, fmt::format("expected a list of {}s", core::dimension_name(d)));
  std::vector<double> values;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar()) fail(key, "expected a list of values");
    try {
      values.push_back(
          core::parse_quantity(list[i].Scalar(), d, fmt::format("{}[{}]", key_path(key), i)));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", where(list[i], key), e.what()));
    }
  }
  return values;
}

std::vector<std::string> MapReader::texts(const std::string& key,
                                          const std::vector<std::string>& fallback) {
  if (!has(key)) return fallback;
  YAML::Node list = child(key);
  if (list.IsScalar()) return {list.Scalar()};
  if (!list.IsSequence()) fail(key, "expected a list of names");
  std::vector<std::string> values;
  for (const auto& item : list) {
    if (!item.IsScalar()) fail(key, "expected a list of names");
    values.push_back(item.Scalar());
  }
  return values;
}

int MapReader::choice_index(const std::string& key, const std::vector<std::string>& names) {
  YAML::Node value = scalar(key);
  if (!value.IsDefined()) return -1;
  const std::string& s = value.Scalar();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == s) return static_cast<int>(i);
  std::string message = fmt::format("expected one of {}, got '{}'", fmt::join(names, " | "), s);
  const std::string guess = closest_key(s, names);
  if (!guess.empty()) message += fmt::format(" (did you mean '{}'?)", guess);
  fail(key, message);
}

void MapReader::refuse_unknown_keys() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string message = fmt::format("unknown key '{}'", key);
    const std::string guess = closest_key(key, known_);
    if (!guess.empty())
      message += fmt::format(" (did you mean '{}'?)", guess);
    else
      message += fmt::format("; known keys here: {}", fmt::join(known_, ", "));
    throw InputError(fmt::format("{}: {}: {}", where(item.first, key), key_path(key), message));
  }
}

} // namespace shockfrac::io::detail
