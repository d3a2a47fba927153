// load_study: the study schema over the same located YAML reader as case files.
#include "io/study_file.hpp"

#include "core/error.hpp"
#include "io/case_reader.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace shockfrac::io {
namespace {

// A YAML value as one line of flow-style text, usable on the right of --set key=value.
void set_flow_style(YAML::Node node) {
  if (node.IsScalar()) return;
  node.SetStyle(YAML::EmitterStyle::Flow);
  if (node.IsSequence())
    for (auto item : node) set_flow_style(item);
  else
    for (auto item : node) set_flow_style(item.second);
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Node copy = YAML::Clone(node);
  set_flow_style(copy);
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

io::StudyOptions read_study(const YAML::Node& root, const std::filesystem::path& file) {
  detail::MapReader top(root, "", std::make_shared<const std::string>(file.string()));
  const auto folder = file.parent_path();

  io::StudyOptions s;
  s.name = top.text("name", file.stem().string());
  const std::string base = top.text("base", "");
  if (base.empty()) top.fail("base", "a study needs a base case file");
  s.base = (folder / base).lexically_normal();
  if (!detail::is_file(s.base.string()))
    top.fail("base", fmt::format("no case file '{}'", s.base.string()));
  const YAML::Node& const_root = root;
  if (top.has("set")) {
    const YAML::Node set = const_root["set"];
    if (!set.IsMap()) top.fail("set", "expected a map of key.path: value");
    top.map("set"); // refuses a key given twice
    for (const auto& item : set)
      s.set.push_back(item.first.Scalar() + "=" + flow_text(item.second));
  }
  if (top.has("vary")) {
    const YAML::Node vary = const_root["vary"];
    if (!vary.IsMap()) top.fail("vary", "expected a map of key.path: [values]");
    top.map("vary"); // refuses a key given twice
    for (const auto& item : vary) {
      io::Variation v{item.first.Scalar(), {}};
      for (const auto& fixed : s.set)
        if (fixed.substr(0, fixed.find('=')) == v.key)
          top.fail("vary",
                   fmt::format("'{}' is both set and varied: keep it in one of them", v.key));
      if (!item.second.IsSequence() || item.second.size() == 0)
        top.fail("vary", fmt::format("'{}' needs a non-empty list of values", v.key));
      for (const auto& value : item.second) v.values.push_back(flow_text(value));
      s.vary.push_back(std::move(v));
    }
  }
  if (s.vary.empty()) top.fail("vary", "a study varies at least one key");
  s.zip = top.boolean("zip", false);
  if (s.zip)
    for (const auto& v : s.vary)
      if (v.values.size() != s.vary.front().values.size())
        top.fail("zip", "zipped lists must have the same length");
  auto read_plot = [&](detail::MapReader p) {
    io::PlotOptions plot;
    plot.x = p.text("x", "");
    plot.y = p.texts("y", {});
    if (plot.x.empty() || plot.y.empty()) p.fail("", "a plot needs x and y");
    p.refuse_unknown_keys();
    return plot;
  };
  if (top.has("plot")) {
    const YAML::Node plot = const_root["plot"];
    if (plot.IsSequence()) {
      for (auto& p : top.list_of_maps("plot")) s.plots.push_back(read_plot(p));
    } else {
      s.plots.push_back(read_plot(top.map("plot")));
    }
  }
  const std::string dir = top.text("dir", "");
  s.dir = dir.empty() ? std::filesystem::path("out/studies") / s.name : std::filesystem::path(dir);
  s.jobs = top.integer("jobs", 0);
  if (s.jobs < 0) top.fail("jobs", "expected a non-negative number of concurrent runs");
  top.refuse_unknown_keys();
  return s;
}

} // namespace

io::StudyOptions parse_study(std::string_view yaml, const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& e) {
    throw InputError(
        fmt::format("{}:{}: not valid YAML: {}", file.string(), e.mark.line + 1, e.msg));
  }
  if (!root.IsMap())
    throw InputError(fmt::format("{}:{}: expected a map of keys at the top level (base: ..., "
                                 "vary: ...), got {}",
                                 file.string(), std::max(root.Mark().line, 0) + 1,
                                 detail::shown_as_root(root)));
  try {
    return read_study(root, file);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}: {}", file.string(), e.mark.line + 1, e.msg));
  }
}

io::StudyOptions load_study(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in || !detail::is_file(file.string()))
    throw InputError(fmt::format("cannot open study file '{}'", file.string()));
  std::stringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), file);
}

} // namespace shockfrac::io
