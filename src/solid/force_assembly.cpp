// Owner-computes force assembly plan (see force_assembly.hpp).
#include "solid/force_assembly.hpp"

#include <algorithm>

namespace shockfrac::solid {

ForceAssembly plan_force_assembly(const Mesh& mesh, int threads) {
  ForceAssembly p;
  p.threads = std::max(1, threads);
  const std::size_t ne = mesh.elements(), nn = mesh.nodes.size();
  const int npe = nodes_per_element(mesh.type), nc = components(mesh.type);
  p.range.resize(p.threads + 1);
  const std::size_t blocks = (ne + ForceAssembly::block - 1) / ForceAssembly::block;
  for (int t = 0; t <= p.threads; ++t)
    p.range[t] = std::min(ne, blocks * t / p.threads * ForceAssembly::block);
  // The range that first touched each node; shared once another one does.
  std::vector<std::int32_t> owner(nn, -1);
  p.shared.assign(nn, 0);
  for (int t = 0; t < p.threads; ++t)
    for (std::size_t e = p.range[t]; e < p.range[t + 1]; ++e)
      for (int a = 0; a < npe; ++a) {
        const auto n = mesh.node(e, a);
        if (owner[n] < 0)
          owner[n] = t;
        else if (owner[n] != t)
          p.shared[n] = 1;
      }
  p.slot.assign(ne, -1);
  std::int32_t slots = 0;
  for (std::size_t e = 0; e < ne; ++e)
    for (int a = 0; a < npe; ++a)
      if (p.shared[mesh.node(e, a)]) {
        p.slot[e] = slots++;
        break;
      }
  std::vector<std::int32_t> id(nn, -1);
  for (std::size_t n = 0; n < nn; ++n)
    if (p.shared[n]) {
      id[n] = static_cast<std::int32_t>(p.shared_ids.size());
      p.shared_ids.push_back(static_cast<std::uint32_t>(n));
    }
  // CSR by shared node; filled in ascending element order.
  p.first.assign(p.shared_ids.size() + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
    if (p.slot[e] >= 0)
      for (int a = 0; a < npe; ++a)
        if (const auto n = mesh.node(e, a); p.shared[n]) ++p.first[id[n] + 1];
  for (std::size_t i = 0; i < p.shared_ids.size(); ++i) p.first[i + 1] += p.first[i];
  p.entries.resize(p.first.back());
  std::vector<std::uint32_t> fill(p.first.begin(), p.first.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)
    if (p.slot[e] >= 0)
      for (int a = 0; a < npe; ++a)
        if (const auto n = mesh.node(e, a); p.shared[n])
          p.entries[fill[id[n]]++] = static_cast<std::uint32_t>(p.slot[e]) * npe + a;
  p.deferred.assign(static_cast<std::size_t>(slots) * npe * nc, 0.0);
  return p;
}

void add_deferred_forces(const ForceAssembly& p, int nc, double* f, int t, int nt) {
  const std::size_t ns = p.shared_ids.size();
  const std::size_t begin = ns * t / nt, end = ns * (t + 1) / nt;
  for (std::size_t i = begin; i < end; ++i) {
    double* fn = f + static_cast<std::size_t>(p.shared_ids[i]) * nc;
    for (std::uint32_t k = p.first[i]; k < p.first[i + 1]; ++k)
      for (int c = 0; c < nc; ++c)
        fn[c] += p.deferred[static_cast<std::size_t>(p.entries[k]) * nc + c];
  }
}

} // namespace shockfrac::solid
