// Internal to io/case*: a YAML map node read key by key, with its key path for messages and
// a record of the keys asked for, so that unknown keys can be refused with a suggestion.
#pragma once

#include "core/units.hpp"

#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace shockfrac::io::detail {

/// Whether `path` names a regular file (false for a folder, a missing file or an impossible name).
bool is_file(const std::string& path);

/// What a top-level YAML node that is not a map is, for messages ("a list", "the single value
/// 'x'").
std::string shown_as_root(const YAML::Node& root);

class MapReader {
public:
  /// `overrides` are the --set assignments ("key.path=value"): errors in the keys they set name
  /// them instead of a line of `source`.
  MapReader(YAML::Node node, std::string path, std::shared_ptr<const std::string> source,
            std::shared_ptr<const std::vector<std::string>> overrides = {});

  const std::string& path() const { return path_; }
  bool has(const std::string& key);
  bool is_map(const std::string& key); // present and a block of keys
  MapReader map(const std::string& key);
  std::vector<MapReader> list_of_maps(const std::string& key);

  double quantity(const std::string& key, core::Dimension d, double fallback);
  double number(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::vector<double> quantities(const std::string& key, core::Dimension d,
                                 const std::vector<double>& fallback);
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback);

  /// One of the named options (an enum's name table, io/enum_names.hpp), or the fallback.
  template <class E>
  E choice(const std::string& key, std::span<const std::pair<const char*, E>> options, E fallback) {
    std::vector<std::string> names;
    for (const auto& o : options) names.emplace_back(o.first);
    const int index = choice_index(key, names);
    return index < 0 ? fallback : options[index].second;
  }
  template <class E>
  E choice(const std::string& key, std::initializer_list<std::pair<const char*, E>> options,
           E fallback) {
    return choice(key, std::span<const std::pair<const char*, E>>(options.begin(), options.size()),
                  fallback);
  }

  /// Throws for the first key of the map that no call asked for ("did you mean ...").
  void refuse_unknown_keys() const;

  /// Throws an InputError located at `key` (or at the map itself when key is empty).
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// The same for a dotted key path below this map ("fluid.eos.gamma"), located at the deepest
  /// node of the path the file has.
  [[noreturn]] void fail_at_path(const std::string& dotted, const std::string& message) const;

private:
  void refuse_repeated_keys() const;
  YAML::Node child(const std::string& key) const;
  YAML::Node scalar(const std::string& key);
  int choice_index(const std::string& key, const std::vector<std::string>& names);
  std::string where(const YAML::Node& node, const std::string& key) const;
  std::string key_path(const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> source_;
  std::shared_ptr<const std::vector<std::string>> overrides_;
  std::vector<std::string> known_;
};

} // namespace shockfrac::io::detail
