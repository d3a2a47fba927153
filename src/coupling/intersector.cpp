// Intersector: exact row binning, ray casting with a symbolic-perturbation tie-break, parity
// classification, interface faces, refresh (physics.md 3.2).
#include "coupling/intersector.hpp"

#include "coupling/fluid_reach.hpp"
#include "coupling/wall_corners.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace shockfrac::coupling {

Lattice Lattice::dense(Geometry g, std::array<std::vector<double>, 3> centres) {
  Lattice l;
  l.geometry = g;
  for (int a = 0; a < 3; ++a)
    if (centres[a].empty()) centres[a] = {0.0};
  l.centre = std::move(centres);
  const auto n = l.cells();
  l.stride = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
  l.storage = std::size_t(n[0]) * n[1] * n[2];
  return l;
}

namespace {

struct RayHit {
  double coord = 0.0;
  std::uint32_t face = 0;
  Vec3 bary{};
};

// Edge function of the projected edge P -> Q at q, exactly antisymmetric in (P, Q), never zero:
// ties are broken by the symbolic perturbation q + (eps, eps^2).
double edge_function(double pb, double pc, double qb, double qc, double xb, double xc) {
  const bool swap = qb < pb || (qb == pb && qc < pc);
  if (swap) {
    std::swap(pb, qb);
    std::swap(pc, qc);
  }
  double e = (qb - pb) * (xc - pc) - (qc - pc) * (xb - pb);
  if (e == 0.0) e = (qc != pc) ? -(qc - pc) : (qb - pb);
  if (e == 0.0) e = 0.0; // coincident P and Q: a degenerate face, never counted
  return swap ? -e : e;
}

bool axis_active(Geometry g, int a) {
  return a < dimensions(g);
}

std::pair<int, int> index_range(const std::vector<double>& c, double lo, double hi) {
  const auto b = std::lower_bound(c.begin(), c.end(), lo);
  const auto e = std::upper_bound(c.begin(), c.end(), hi);
  return {int(b - c.begin()), int(std::max(b, e) - c.begin())};
}

} // namespace

Intersector::Intersector(Lattice lattice, double research_fraction, int min_gap_cells,
                         const RankExchange* ranks)
    : lattice_(std::move(lattice)), research_fraction_(research_fraction),
      min_gap_cells_(min_gap_cells), ranks_(ranks) {
  min_width_ = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) { // the whole grid's: every rank re-searches at the same step
    const auto& c =
        lattice_.global_centre[a].empty() ? lattice_.centre[a] : lattice_.global_centre[a];
    for (std::size_t i = 1; i < c.size(); ++i) min_width_ = std::min(min_width_, c[i] - c[i - 1]);
  }
  active_.assign(lattice_.storage, 1);
}

void Intersector::cast_rays(const Lattice& lattice, const Surface& s, int a,
                            std::vector<std::uint8_t>* classify, std::vector<EdgeHits>* edges) {
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  const auto n = lattice.cells();
  const bool tri = s.nodes_per_face() == 3;
  const std::size_t rows = std::size_t(n[b]) * n[c];
  // Exact bins: every face is listed in the rows whose ray line can meet its bounding box.
  std::vector<std::uint32_t> start(rows + 1, 0);
  std::vector<std::array<int, 4>> range(s.faces.size());
  for (std::size_t f = 0; f < s.faces.size(); ++f) {
    std::array<int, 4> r{0, 1, 0, 1};
    for (int t = 0; t < 2; ++t) {
      const int ax = t == 0 ? b : c;
      if (!axis_active(s.geometry, ax)) continue;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < s.nodes_per_face(); ++k) {
        lo = std::min(lo, s.x[s.faces[f][k]][ax]);
        hi = std::max(hi, s.x[s.faces[f][k]][ax]);
      }
      const auto [i0, i1] = index_range(lattice.centre[ax], lo, hi);
      r[2 * t] = i0;
      r[2 * t + 1] = i1;
    }
    range[f] = r;
    for (int jc = r[2]; jc < r[3]; ++jc)
      for (int jb = r[0]; jb < r[1]; ++jb) ++start[std::size_t(jc) * n[b] + jb + 1];
  }
  for (std::size_t r = 0; r < rows; ++r) start[r + 1] += start[r];
  std::vector<std::uint32_t> list(start[rows]);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < s.faces.size(); ++f) {
      const auto& r = range[f];
      for (int jc = r[2]; jc < r[3]; ++jc)
        for (int jb = r[0]; jb < r[1]; ++jb)
          list[fill[std::size_t(jc) * n[b] + jb]++] = std::uint32_t(f);
    }
  }
  const auto& xa = lattice.centre[a];
  std::vector<std::vector<EdgeHits>> row_edges(rows);
#pragma omp parallel
  {
    std::vector<RayHit> hits;
#pragma omp for schedule(dynamic, 16)
    for (std::ptrdiff_t row = 0; row < std::ptrdiff_t(rows); ++row) {
      const int jb = int(row % n[b]), jc = int(row / n[b]);
      const double qb = lattice.centre[b][jb], qc = lattice.centre[c][jc];
      hits.clear();
      for (std::uint32_t l = start[row]; l < start[row + 1]; ++l) {
        const std::uint32_t f = list[l];
        const auto& nd = s.faces[f];
        if (tri) {
          const Vec3 &p0 = s.x[nd[0]], &p1 = s.x[nd[1]], &p2 = s.x[nd[2]];
          const double e0 = edge_function(p1[b], p1[c], p2[b], p2[c], qb, qc);
          const double e1 = edge_function(p2[b], p2[c], p0[b], p0[c], qb, qc);
          const double e2 = edge_function(p0[b], p0[c], p1[b], p1[c], qb, qc);
          if (e0 == 0.0 || e1 == 0.0 || e2 == 0.0) continue;
          const bool pos = e0 > 0.0;
          if ((e1 > 0.0) != pos || (e2 > 0.0) != pos) continue;
          const double sum = e0 + e1 + e2;
          const Vec3 w{e0 / sum, e1 / sum, e2 / sum};
          hits.push_back({w[0] * p0[a] + w[1] * p1[a] + w[2] * p2[a], f, w});
        } else if (s.nodes_per_face() == 1) {
          hits.push_back({s.x[nd[0]][0], f, {1.0, 0.0, 0.0}});
        } else {
          // Segments in (x, r): the one active transverse coordinate, half-open crossing rule.
          const int o = a == 0 ? 1 : 0;
          const double q = o == b ? qb : qc;
          const Vec3 &p0 = s.x[nd[0]], &p1 = s.x[nd[1]];
          if ((p0[o] > q) == (p1[o] > q)) continue;
          const double t = (q - p0[o]) / (p1[o] - p0[o]);
          hits.push_back({p0[a] + t * (p1[a] - p0[a]), f, {1.0 - t, t, 0.0}});
        }
      }
      std::sort(hits.begin(), hits.end(),
                [](const RayHit& u, const RayHit& v) { return u.coord < v.coord; });
      std::array<int, 3> ijk{};
      ijk[b] = jb;
      ijk[c] = jc;
      auto cell = [&](int i) {
        ijk[a] = i;
        return lattice.index(ijk[0], ijk[1], ijk[2]);
      };
      auto to_hit = [&](const RayHit& h) {
        return SurfaceHit{h.face, h.bary, face_point(s, h.face, h.bary), face_normal(s, h.face),
                          face_velocity(s, h.face, h.bary)};
      };
      std::size_t k = 0;
      for (int i = 0; i < n[a]; ++i) {
        while (k < hits.size() && hits[k].coord < xa[i]) ++k;
        if (classify) (*classify)[cell(i)] = (k % 2 == 0) ? 1 : 0;
        if (edges && i + 1 < n[a] && k < hits.size() && hits[k].coord < xa[i + 1]) {
          std::size_t last = k;
          while (last + 1 < hits.size() && hits[last + 1].coord < xa[i + 1]) ++last;
          row_edges[row].push_back({cell(i), cell(i + 1), a, to_hit(hits[k]), to_hit(hits[last])});
        }
      }
    }
  }
  if (edges)
    for (auto& r : row_edges) edges->insert(edges->end(), r.begin(), r.end());
}

void Intersector::search(const Surface& s) {
  const bool first = searches_ == 0;
  std::vector<std::uint8_t> old;
  if (!first) old = active_;
  std::fill(active_.begin(), active_.end(), std::uint8_t(1));
  edges_.clear();
  for (int a = 0; a < dimensions(lattice_.geometry); ++a)
    cast_rays(lattice_, s, a, a == 0 ? &active_ : nullptr, &edges_);
  closed_ =
      ranks_ ? close_across_ranks(s) : close_unreachable_fluid(lattice_, min_gap_cells_, active_);
  build_interface();
  swept_.clear();
  if (!first)
    for (std::size_t c = 0; c < active_.size(); ++c)
      if (old[c] == 0 && active_[c] == 1) swept_.push_back(c);
  x_search_ = s.x;
  faces_at_search_ = s.faces.size();
  ++searches_;
}

void Intersector::build_interface() {
  faces_.clear();
  std::unordered_map<std::size_t, std::size_t> edge_of; // lower * 3 + axis -> edges_ index
  for (std::size_t k = 0; k < edges_.size(); ++k)
    edge_of[edges_[k].lower * 3 + std::size_t(edges_[k].axis)] = k;
  std::unordered_set<std::size_t> matched;
  for (const auto& e : edges_) {
    const bool lo = active_[e.lower] != 0, hi = active_[e.upper] != 0;
    if (lo == hi) continue;
    InterfaceCrossing f;
    f.axis = e.axis;
    f.side = lo ? 1 : -1;
    f.fluid_cell = lo ? e.lower : e.upper;
    f.inactive_cell = lo ? e.upper : e.lower;
    f.hit = lo ? e.near_lower : e.near_upper;
    faces_.push_back(f);
    matched.insert(e.lower * 3 + std::size_t(e.axis));
  }
  const std::size_t edge_faces = faces_.size();
  // Active/inactive pairs without a crossing (only in degenerate geometry): the face midpoint.
  unmatched_ = 0;
  borrowed_ = 0;
  inactive_ = 0;
  const auto n = lattice_.cells();
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t cell = lattice_.index(i, j, k);
        if (!active_[cell]) ++inactive_;
        const std::array<int, 3> ijk{i, j, k};
        for (int a = 0; a < dimensions(lattice_.geometry); ++a) {
          if (ijk[a] + 1 >= n[a]) continue;
          const std::size_t up = cell + std::size_t(lattice_.stride[a]);
          if (active_[cell] == active_[up] || matched.count(cell * 3 + std::size_t(a))) continue;
          InterfaceCrossing f;
          f.axis = a;
          f.side = active_[cell] ? 1 : -1;
          f.fluid_cell = active_[cell] ? cell : up;
          f.inactive_cell = active_[cell] ? up : cell;
          std::array<double, 3> mid{};
          for (int d = 0; d < 3; ++d) mid[d] = lattice_.centre[d][ijk[d]];
          mid[a] = 0.5 * (lattice_.centre[a][ijk[a]] + lattice_.centre[a][ijk[a] + 1]);
          // The surface passes within round-off of a cell centre, so the rays along different
          // axes disagree by one edge: borrow the nearest crossing of the adjacent edges.
          const SurfaceHit* best = nullptr;
          double best_d = std::numeric_limits<double>::infinity();
          if (ijk[a] > 0)
            if (auto it =
                    edge_of.find((cell - std::size_t(lattice_.stride[a])) * 3 + std::size_t(a));
                it != edge_of.end()) {
              best = &edges_[it->second].near_upper;
              best_d = std::abs(best->point[a] - mid[a]);
            }
          if (auto it = edge_of.find(up * 3 + std::size_t(a)); it != edge_of.end()) {
            const SurfaceHit* h = &edges_[it->second].near_lower;
            if (std::abs(h->point[a] - mid[a]) < best_d) best = h;
          }
          if (best) {
            f.hit = *best;
            ++borrowed_;
          } else {
            f.matched = false;
            f.hit.face = std::numeric_limits<std::uint32_t>::max();
            f.hit.point = mid;
            f.hit.normal[a] = -double(f.side);
            ++unmatched_;
          }
          faces_.push_back(f);
        }
      }
  // theta from the fluid cell's centre along the edge.
  for (auto& f : faces_) {
    const auto& c = lattice_.centre[f.axis];
    const std::size_t lower = f.side > 0 ? f.fluid_cell : f.inactive_cell;
    const int i = lattice_.axis_index(lower, f.axis);
    const double x_lo = c[i], x_hi = c[i + 1];
    const double xi = f.side > 0 ? x_lo : x_hi;
    f.theta = std::clamp(std::abs(f.hit.point[f.axis] - xi) / (x_hi - x_lo), 0.0, 1.0);
  }
  if (ranks_) keep_own_faces(edge_faces);
  mark_corners();
}

void Intersector::mark_corners() {
  mark_corner_faces(faces_, corner_order_, corner_);
}

void Intersector::refresh(const Surface& s) {
  for (auto& f : faces_) {
    if (!f.matched) continue;
    f.hit.point = face_point(s, f.hit.face, f.hit.bary);
    f.hit.normal = face_normal(s, f.hit.face);
    f.hit.velocity = face_velocity(s, f.hit.face, f.hit.bary);
  }
  mark_corners();
}

bool Intersector::update(const Surface& s, bool topology_changed) {
  bool full = topology_changed || searches_ == 0 || s.faces.size() != faces_at_search_ ||
              s.x.size() != x_search_.size();
  if (!full) {
    const double limit2 = std::pow(research_fraction_ * min_width_, 2);
    for (std::size_t p = 0; p < s.x.size() && !full; ++p) {
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d) d2 += std::pow(s.x[p][d] - x_search_[p][d], 2);
      full = d2 > limit2;
    }
  }
  if (full) {
    search(s);
    return true;
  }
  refresh(s);
  swept_.clear();
  return false;
}

double Intersector::inactive_volume() const {
  const auto n = lattice_.cells();
  std::array<std::vector<double>, 3> w;
  for (int a = 0; a < 3; ++a) {
    const auto& c = lattice_.centre[a];
    w[a].assign(c.size(), 1.0);
    if (c.size() < 2) continue;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double lo = i == 0 ? c[0] - 0.5 * (c[1] - c[0]) : 0.5 * (c[i] + c[i - 1]);
      const double hi =
          i + 1 == c.size() ? c[i] + 0.5 * (c[i] - c[i - 1]) : 0.5 * (c[i] + c[i + 1]);
      w[a][i] = hi - lo;
    }
  }
  const bool axi = lattice_.geometry == Geometry::axisymmetric;
  double vol = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (!active_[lattice_.index(i, j, k)])
          vol += w[0][i] * w[1][j] * w[2][k] * (axi ? lattice_.centre[1][j] : 1.0);
  return vol;
}

} // namespace shockfrac::coupling
