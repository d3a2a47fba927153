// Damage average, crack components (union-find) and fracture area over a solid model.
#include "diagnostics/solid_diagnostics.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace shockfrac::diagnostics {

double damage_average(const solid::SolidModel& model) {
  const auto states = model.states();
  double dv = 0.0, v = 0.0;
  for (std::size_t e = 0; e < states.size(); ++e) {
    dv += states[e].D * model.element_volume(e);
    v += model.element_volume(e);
  }
  return v > 0.0 ? dv / v : 0.0;
}

double damage_max(const solid::SolidModel& model) {
  double d = 0.0;
  for (const auto& s : model.states()) d = std::max(d, s.D);
  return d;
}

namespace {

// Component root of every element (eroded elements joined through shared nodes; intact
// elements are their own roots and are ignored by the callers).
std::vector<std::uint32_t> crack_roots(const solid::SolidModel& model) {
  const auto& mesh = model.mesh();
  const auto states = model.states();
  const int npe = solid::nodes_per_element(mesh.type);
  std::vector<std::uint32_t> parent(states.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  constexpr auto none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> owner(mesh.nodes.size(), none);
  for (std::uint32_t e = 0; e < states.size(); ++e) {
    if (!states[e].eroded) continue;
    for (int a = 0; a < npe; ++a) {
      auto& o = owner[mesh.node(e, a)];
      if (o == none)
        o = e;
      else
        parent[find(e)] = find(o);
    }
  }
  for (std::uint32_t e = 0; e < states.size(); ++e) parent[e] = find(e);
  return parent;
}

} // namespace

std::size_t crack_count(const solid::SolidModel& model) {
  const auto states = model.states();
  const auto root = crack_roots(model);
  std::size_t n = 0;
  for (std::uint32_t e = 0; e < states.size(); ++e)
    if (states[e].eroded && root[e] == e) ++n;
  return n;
}

std::optional<CrackExtent> largest_crack(const solid::SolidModel& model) {
  const auto states = model.states();
  const auto root = crack_roots(model);
  std::vector<double> volume(states.size(), 0.0);
  for (std::size_t e = 0; e < states.size(); ++e)
    if (states[e].eroded) volume[root[e]] += model.element_volume(e);
  const auto top = std::max_element(volume.begin(), volume.end());
  if (top == volume.end() || *top <= 0.0) return std::nullopt;
  const auto id = static_cast<std::uint32_t>(top - volume.begin());
  CrackExtent c;
  c.volume = model.body_factor() * *top;
  c.x_min = std::numeric_limits<double>::max();
  c.x_max = -c.x_min;
  for (std::size_t e = 0; e < states.size(); ++e) {
    if (!states[e].eroded || root[e] != id) continue;
    const double x = model.centroid(e)[0];
    c.x_mean += model.element_volume(e) * x / *top;
    c.x_min = std::min(c.x_min, x);
    c.x_max = std::max(c.x_max, x);
    ++c.elements;
  }
  return c;
}

double fracture_area(const solid::SolidModel& model) {
  const auto& mesh = model.mesh();
  const auto states = model.states();
  const int nf = solid::faces_per_element(mesh.type);
  double area = 0.0;
  for (std::size_t e = 0; e < states.size(); ++e) {
    if (!states[e].eroded) continue;
    for (int f = 0; f < nf; ++f) {
      const auto nb = mesh.adjacency[e * nf + f];
      if (nb >= 0 && !states[nb].eroded)
        area += solid::face_area(mesh, solid::element_face(mesh, e, f));
    }
  }
  return model.body_factor() * area;
}

FractureSummary fracture_summary(const solid::SolidModel& model) {
  FractureSummary s;
  const auto events = model.erosion_events();
  s.eroded = model.eroded_count(); // with those of earlier shots
  s.occurred = !events.empty();
  const auto states = model.states();
  for (std::size_t e = 0; e < states.size(); ++e)
    if (states[e].eroded) s.eroded_volume += model.body_factor() * model.element_volume(e);
  if (s.occurred) {
    s.first_time = events.front().time;
    s.first_position = events.front().position;
    const auto n = std::min<std::size_t>(
        events.size(), static_cast<std::size_t>(model.options().fracture_elements));
    double x = 0.0;
    for (std::size_t i = 0; i < n; ++i) x += events[i].position[0];
    s.location_x = x / static_cast<double>(n);
    s.critical_zone = model.first_critical_zone();
  }
  s.cracks = crack_count(model);
  s.largest_crack = largest_crack(model);
  s.area = fracture_area(model);
  return s;
}

SolidSummary summarize(const solid::SolidModel& model) {
  return {damage_average(model), damage_max(model), model.peak_sigma1(),
          model.peak_sigma1_before_fracture(), fracture_summary(model)};
}

} // namespace shockfrac::diagnostics
