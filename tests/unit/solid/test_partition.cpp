// The solid's partition (partition.hpp, local_part.hpp) and the partitioned step
// (partitioned_solid.hpp) emulated on one process: every element owned once, node owners and
// ghost sets as defined, the links' two sides matching, and pieces stepped with their exchanges
// keeping the serial run's bits (tri3 with nonlocal damage and erosion, tet4 with local damage;
// tri3 loaded on its wetted faces, those opened by erosion included, as coupled runs load it);
// odd pieces built from the bytes rank 0 sends (piece_bytes.hpp), and those bytes round-trip.
#include "core/error.hpp"
#include "solid/mesh_generation.hpp"
#include "solid/partition.hpp"
#include "solid/partition_bisection.hpp"
#include "solid/partitioned_solid.hpp"
#include "solid/piece_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <omp.h>
#include <span>

using namespace shockfrac;
using namespace shockfrac::solid;

namespace {

Vec3 centroid_of(const Mesh& m, std::size_t e) {
  const int npe = nodes_per_element(m.type);
  Vec3 c{0, 0, 0};
  for (int a = 0; a < npe; ++a)
    for (int k = 0; k < 3; ++k) c[k] += m.nodes[m.node(e, a)][k] / npe;
  return c;
}

// The ghosts of part p by their definition, element by element.
std::vector<std::uint32_t> brute_force_ghosts(const Mesh& m, const std::vector<std::int32_t>& owner,
                                              int p, double radius) {
  const int npe = nodes_per_element(m.type);
  std::vector<std::uint8_t> owned_node(m.nodes.size(), 0);
  for (std::size_t e = 0; e < m.elements(); ++e)
    if (owner[e] == p)
      for (int a = 0; a < npe; ++a) owned_node[m.node(e, a)] = 1;
  std::vector<std::uint32_t> ghosts;
  for (std::size_t g = 0; g < m.elements(); ++g) {
    if (owner[g] == p) continue;
    bool ghost = false;
    for (int a = 0; a < npe; ++a) ghost |= owned_node[m.node(g, a)] != 0;
    for (std::size_t e = 0; e < m.elements() && !ghost && radius > 0; ++e) {
      if (owner[e] != p) continue;
      const Vec3 a = centroid_of(m, e), b = centroid_of(m, g);
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
      ghost = d2 <= radius * radius * (1.0 + 1e-6) * (1.0 + 1e-6);
    }
    if (ghost) ghosts.push_back(std::uint32_t(g));
  }
  for (const FaceTag plane : {FaceTag::symmetry_y, FaceTag::symmetry_z}) { // the planes' carriers
    std::uint32_t carrier = std::uint32_t(-1);
    for (const auto& f : m.faces)
      if (f.tag == plane) carrier = std::min(carrier, f.element);
    if (radius > 0 && carrier != std::uint32_t(-1) && owner[carrier] != p)
      ghosts.push_back(carrier);
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  return ghosts;
}

void expect_valid_partition(const Mesh& mesh, int parts, PartitionMethod method, double radius) {
  const ElementPartition p = make_partition(mesh, parts, method, radius);
  ASSERT_EQ(p.owner.size(), mesh.elements());
  std::vector<std::size_t> count(parts, 0);
  for (const auto o : p.owner) {
    ASSERT_GE(o, 0);
    ASSERT_LT(o, parts);
    ++count[o];
  }
  const double ideal = double(mesh.elements()) / parts;
  for (int q = 0; q < parts; ++q) // METIS's default imbalance is 1.03; bisection splits evenly
    EXPECT_LE(count[q], (method == PartitionMethod::metis ? 1.03 : 1.0) * ideal + 1) << q;
  const int npe = nodes_per_element(mesh.type);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    std::size_t lowest = mesh.elements();
    for (std::size_t e = 0; e < mesh.elements() && lowest == mesh.elements(); ++e)
      for (int a = 0; a < npe; ++a)
        if (mesh.node(e, a) == n) lowest = e;
    EXPECT_EQ(p.node_owner[n], p.owner[lowest]);
  }
  for (int q = 0; q < parts; ++q)
    EXPECT_EQ(p.ghosts[q], brute_force_ghosts(mesh, p.owner, q, radius)) << "part " << q;
  EXPECT_EQ(make_partition(mesh, parts, method, radius).owner, p.owner); // deterministic

  // Pieces: a node's every element is local if the node belongs to an owned element; the two
  // sides of every link name the same global nodes and elements.
  std::vector<LocalPart> pieces;
  for (int q = 0; q < parts; ++q) pieces.push_back(make_local_part(mesh, p, q));
  for (const auto& piece : pieces) {
    std::size_t owned = 0;
    for (const auto o : piece.owned_element) owned += o;
    EXPECT_EQ(owned, count[piece.rank]);
    for (const auto& link : piece.links) {
      const auto& other = pieces[link.rank];
      const auto back = std::find_if(other.links.begin(), other.links.end(),
                                     [&](const auto& l) { return l.rank == piece.rank; });
      ASSERT_NE(back, other.links.end());
      ASSERT_EQ(link.send_nodes.size(), back->receive_nodes.size());
      for (std::size_t i = 0; i < link.send_nodes.size(); ++i)
        EXPECT_EQ(piece.node_global[link.send_nodes[i]], other.node_global[back->receive_nodes[i]]);
      ASSERT_EQ(link.send_elements.size(), back->receive_elements.size());
      for (std::size_t i = 0; i < link.send_elements.size(); ++i)
        EXPECT_EQ(piece.element_global[link.send_elements[i]],
                  other.element_global[back->receive_elements[i]]);
    }
    std::size_t halo = 0, received = 0;
    for (const auto o : piece.owned_node) halo += !o;
    for (const auto& link : piece.links) received += link.receive_nodes.size();
    EXPECT_EQ(received, halo); // every halo node has its owner's value
  }
}

} // namespace

TEST(SolidPartition, MetisOwnsEveryElementOnceWithTheDefinedGhosts) {
  ASSERT_TRUE(metis_available());
  const Mesh mesh = axisymmetric_rectangle(2e-3, 1e-3, 24, 12);
  for (const int parts : {2, 3, 4}) {
    expect_valid_partition(mesh, parts, PartitionMethod::metis, 0.0);
    expect_valid_partition(mesh, parts, PartitionMethod::metis, 0.25e-3);
  }
}

TEST(SolidPartition, BisectionOwnsEveryElementOnceWithTheDefinedGhosts) {
  const Mesh mesh = axisymmetric_rectangle(2e-3, 1e-3, 24, 12);
  for (const int parts : {2, 3, 4}) {
    expect_valid_partition(mesh, parts, PartitionMethod::bisection, 0.0);
    expect_valid_partition(mesh, parts, PartitionMethod::bisection, 0.25e-3);
  }
  const Mesh tets = cylinder_mesh(Geometry::three_d, 2e-3, 2e-3, 0.4e-3);
  expect_valid_partition(tets, 3, PartitionMethod::bisection, 0.0);
  expect_valid_partition(tets, 3, PartitionMethod::metis, 0.5e-3);
}

TEST(SolidPartition, RefusesMorePartsThanElements) {
  const Mesh mesh = bar_mesh(1e-3, 3);
  EXPECT_THROW(partition_elements(mesh, 4, PartitionMethod::bisection), InputError);
  EXPECT_THROW(partition_elements(mesh, 0, PartitionMethod::metis), InputError);
}

namespace {

// The pieces stepped together on one process, each exchange a copy between them.
struct Emulation {
  std::vector<std::unique_ptr<PartitionedSolid>> pieces;

  const LocalPart::Link& link_from(int from, int to) const {
    for (const auto& l : pieces[from]->part().links)
      if (l.rank == to) return l;
    throw std::logic_error("no link");
  }
  void exchange(bool nodes) {
    for (std::size_t r = 0; r < pieces.size(); ++r)
      for (const auto& link : pieces[r]->part().links) {
        const auto& back = link_from(link.rank, int(r));
        if (nodes)
          pieces[r]->unpack_nodes(link.receive_nodes,
                                  pieces[link.rank]->pack_nodes(back.send_nodes));
        else
          pieces[r]->unpack_elements(link.receive_elements,
                                     pieces[link.rank]->pack_elements(back.send_elements));
      }
  }
};

// A pressure (Pa) at every Gauss point of `faces` varying along x (the coupled runs' loads).
std::vector<double> pressures_along_x(std::span<const SurfaceFace> faces, double amplitude,
                                      double length) {
  std::vector<double> p;
  for (const auto& f : faces)
    for (int g = 0; g < f.n_gauss; ++g) p.push_back(amplitude * (1.0 + f.gauss[g].x[0] / length));
  return p;
}

// wetted: the load of a coupled run, on every wetted face (faces opened by erosion too), each
// piece's faces those of the whole body's surface rebuilt from every piece's erosions
// (run/coupled_solid_ranks.hpp); else a uniform pressure on the proximal face.
void expect_partitioned_bits(Geometry g, const SolidOptions& o, int parts, int steps,
                             bool expect_erosion, bool wetted = false) {
  SolidModel serial(o, g);
  const SolidModel whole(o, g);
  const double radius = o.damage.regularization.type == Regularization::nonlocal
                            ? o.damage.regularization.length
                            : 0.0;
  const ElementPartition p = make_partition(whole.mesh(), parts, PartitionMethod::metis, radius);
  Emulation run;
  for (int q = 0; q < parts; ++q) // odd pieces as a rank builds them from rank 0's bytes
    run.pieces.push_back(q % 2
                             ? std::make_unique<PartitionedSolid>(
                                   piece_inputs_from_bytes(to_bytes(piece_inputs(whole, p, q))), o)
                             : std::make_unique<PartitionedSolid>(whole, p, q));
  const int nc = serial.components();
  const double eps = 40e6 / (serial.material().lambda0() + 2 * serial.material().mu0());
  std::vector<double> u(nc * serial.nodes(), 0.0);
  for (std::size_t i = 0; i < serial.nodes(); ++i) { // sigma_xx from 0 to 80 MPa along x
    const double x = serial.mesh().nodes[i][0];
    u[nc * i] = eps * x * x / o.body.length;
  }
  serial.set_displacement(u);
  for (auto& piece : run.pieces) {
    std::vector<double> local(nc * piece->part().node_global.size());
    for (std::size_t n = 0; n < piece->part().node_global.size(); ++n)
      for (int c = 0; c < nc; ++c) local[n * nc + c] = u[piece->part().node_global[n] * nc + c];
    piece->model().set_displacement(local);
  }
  if (wetted) { // a notch from the lateral face: its erosion opens faces to the exterior
    Vec3 lo = whole.mesh().nodes[0], hi = lo;
    for (const auto& x : whole.mesh().nodes)
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
    std::vector<std::uint32_t> notch;
    for (std::size_t e = 0; e < whole.elements(); ++e) {
      const Vec3 c = whole.centroid(e);
      if (std::hypot(c[0] - 0.5 * (lo[0] + hi[0]), c[1] - hi[1]) < 0.2e-3)
        notch.push_back(std::uint32_t(e));
    }
    EXPECT_GT(notch.size(), 10u);
    serial.fail(notch);
    for (auto& piece : run.pieces) {
      const auto& held = piece->part().element_global;
      std::vector<std::uint32_t> local;
      for (const auto e : notch)
        if (const auto it = std::lower_bound(held.begin(), held.end(), e);
            it != held.end() && *it == e)
          local.push_back(std::uint32_t(it - held.begin()));
      piece->model().fail(local);
    }
  }
  std::size_t eroded = 0;
  const double dt = serial.stable_dt();
  std::vector<std::uint8_t> whole_eroded(whole.elements(), 0);
  for (int n = 0; n < steps; ++n) {
    const double load = 30e6 * std::sin(0.2 * n);
    if (wetted)
      serial.set_face_pressure(pressures_along_x(serial.wetted_faces(), load, o.body.length));
    else
      serial.set_uniform_pressure("proximal", load);
    eroded += serial.step(dt).eroded;
    for (auto& piece : run.pieces) {
      if (wetted)
        piece->model().set_face_pressure(
            pressures_along_x(piece->model().wetted_faces(), load, o.body.length));
      else
        piece->model().set_uniform_pressure("proximal", load);
      piece->advance_nodes(dt);
    }
    run.exchange(true);
    bool changed = false;
    for (auto& piece : run.pieces) {
      const std::size_t before = piece->model().erosion_events().size();
      piece->advance_elements(dt);
      const auto events = piece->model().erosion_events();
      for (std::size_t i = before; i < events.size(); ++i)
        if (piece->part().owned_element[events[i].element])
          whole_eroded[piece->part().element_global[events[i].element]] = 1, changed = true;
    }
    run.exchange(false);
    if (wetted && changed)
      for (auto& piece : run.pieces)
        piece->assign_wetted_surface(wetted_surface(whole.mesh(), whole_eroded));
  }
  EXPECT_EQ(eroded > 0, expect_erosion);
  const auto su = serial.displacements(), sv = serial.velocities();
  const auto sD = serial.damage_history().D;
  std::size_t owned_eroded = 0;
  for (const auto& piece : run.pieces) {
    const auto& part = piece->part();
    const auto pu = piece->model().displacements(), pv = piece->model().velocities();
    const auto pD = piece->model().damage_history().D;
    std::size_t differ = 0;
    const auto mass = piece->model().nodal_masses();
    for (std::size_t n = 0; n < part.node_global.size(); ++n) { // halo nodes too
      // A halo node none of the piece's intact elements holds any more keeps its last received
      // values (no element or face of the piece reads them) until the next exchange.
      if (!part.owned_node[n] && mass[n] == 0.0) continue;
      for (int c = 0; c < nc; ++c) {
        const auto d = part.node_global[n] * nc + c;
        differ += pu[n * nc + c] != su[d] || pv[n * nc + c] != sv[d];
      }
    }
    for (std::size_t e = 0; e < part.element_global.size(); ++e) {
      differ += pD[e] != sD[part.element_global[e]];
      if (part.owned_element[e]) owned_eroded += piece->model().states()[e].eroded;
    }
    EXPECT_EQ(differ, 0u) << "rank " << part.rank << " of " << parts;
  }
  EXPECT_EQ(owned_eroded, serial.eroded_count());
  if (wetted) { // the erosion opened faces to the exterior: the case the whole surface is for
    EXPECT_GT(serial.eroded_count(), 10u);
    std::size_t exposed = 0;
    for (const auto& f : serial.wetted_faces()) exposed += f.tag == FaceTag::exposed;
    EXPECT_GT(exposed, 0u);
  }
}

} // namespace

TEST(PartitionedSolid, Tri3NonlocalErodingRunKeepsTheSerialBits) {
  omp_set_num_threads(1);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.04e-3;
  o.damage.alpha = 1e-5;
  o.damage.regularization.length = 0.1e-3;
  for (const int parts : {2, 3, 4})
    expect_partitioned_bits(Geometry::axisymmetric, o, parts, 150, true);
}

TEST(PartitionedSolid, Tri3LocalErodingRunKeepsTheSerialBits) {
  omp_set_num_threads(1);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.04e-3;
  o.damage.regularization.type = Regularization::local;
  o.damage.alpha = 1e-5;
  expect_partitioned_bits(Geometry::axisymmetric, o, 3, 60, true);
}

TEST(PartitionedSolid, Tri3WettedLoadWithTheWholeSurfaceKeepsTheSerialBits) {
  omp_set_num_threads(1);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.04e-3;
  o.damage.regularization.type = Regularization::local;
  o.damage.alpha = 1e-5;
  for (const int parts : {2, 3})
    expect_partitioned_bits(Geometry::axisymmetric, o, parts, 60, true, true);
}

TEST(PartitionedSolid, Tet4NonlocalRunKeepsTheSerialBits) {
  omp_set_num_threads(1);
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.2e-3;
  o.damage.alpha = 1e-5;
  o.damage.regularization.length = 0.3e-3;
  expect_partitioned_bits(Geometry::three_d, o, 3, 40, false);
}

TEST(PartitionedSolid, PieceInputsAndMeshRoundTripThroughBytes) {
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.2e-3;
  o.damage.scatter.distribution = StrengthDistribution::weibull; // strengths per element
  const SolidModel whole(o, Geometry::three_d);
  const ElementPartition p = make_partition(whole.mesh(), 3, PartitionMethod::metis, 0.3e-3);
  const PieceInputs a = piece_inputs(whole, p, 2);
  const std::vector<std::uint8_t> bytes = to_bytes(a);
  const PieceInputs b = piece_inputs_from_bytes(bytes);
  EXPECT_EQ(b.part.rank, 2);
  EXPECT_EQ(b.part.element_global, a.part.element_global);
  EXPECT_EQ(b.part.node_global, a.part.node_global);
  EXPECT_EQ(b.part.owned_element, a.part.owned_element);
  EXPECT_EQ(b.part.owned_node, a.part.owned_node);
  ASSERT_EQ(b.part.links.size(), a.part.links.size());
  for (std::size_t i = 0; i < a.part.links.size(); ++i) {
    EXPECT_EQ(b.part.links[i].rank, a.part.links[i].rank);
    EXPECT_EQ(b.part.links[i].send_nodes, a.part.links[i].send_nodes);
    EXPECT_EQ(b.part.links[i].receive_elements, a.part.links[i].receive_elements);
  }
  ASSERT_FALSE(a.strength.empty());
  EXPECT_EQ(b.strength, a.strength);
  EXPECT_EQ(b.critical_dt, a.critical_dt);
  EXPECT_EQ(b.window_length, a.window_length);
  EXPECT_EQ(b.part.mesh.connectivity, a.part.mesh.connectivity);
  EXPECT_EQ(b.part.mesh.adjacency, a.part.mesh.adjacency);
  EXPECT_EQ(b.part.mesh.nodes, a.part.mesh.nodes);
  ASSERT_EQ(b.part.mesh.faces.size(), a.part.mesh.faces.size());
  for (std::size_t f = 0; f < a.part.mesh.faces.size(); ++f)
    EXPECT_EQ(b.part.mesh.faces[f].tag, a.part.mesh.faces[f].tag);
  // The whole mesh (coupled runs send it to every rank).
  const Mesh m = mesh_from_bytes(to_bytes(whole.mesh()));
  EXPECT_EQ(m.connectivity, whole.mesh().connectivity);
  EXPECT_EQ(m.nodes, whole.mesh().nodes);
  EXPECT_EQ(m.symmetry, whole.mesh().symmetry);
  EXPECT_EQ(m.type, whole.mesh().type);
  // A truncated message is refused.
  EXPECT_THROW(piece_inputs_from_bytes(std::span(bytes).first(bytes.size() - 3)), InputError);
}

// A shot sequence on several ranks (physics.md 6.4): rank 0's body inherits the previous shot's
// damage; each piece built from its bytes carries it: D and the removed elements as the whole
// body's, and the owned nodes' masses after the removal to the bit.
TEST(PartitionedSolid, PiecesInheritThePreviousShotsDamage) {
  SolidOptions o;
  o.body.length = 2e-3, o.body.diameter = 2e-3;
  o.h = 0.1e-3;
  SolidModel whole(o, Geometry::axisymmetric);
  const ElementPartition p = make_partition(whole.mesh(), 3, PartitionMethod::metis, 0.0);
  EXPECT_TRUE(piece_inputs(whole, p, 1).inherited.D.empty()); // a first shot carries nothing
  DamageHistory previous;
  for (std::size_t e = 0; e < whole.elements(); ++e) {
    const Vec3 c = whole.centroid(e);
    previous.D.push_back(0.5 * c[0] / o.body.length);
    previous.removed.push_back(std::abs(c[0] - 1e-3) < 0.1e-3 && c[1] > 0.6e-3); // a crack
  }
  whole.inherit_damage(previous);
  ASSERT_GT(whole.eroded_count(), 10u);
  for (int q = 0; q < 3; ++q) {
    const PartitionedSolid piece(piece_inputs_from_bytes(to_bytes(piece_inputs(whole, p, q))), o);
    const auto& part = piece.part();
    const auto states = piece.model().states();
    std::size_t removed = 0;
    for (std::size_t le = 0; le < part.element_global.size(); ++le) {
      const auto e = part.element_global[le];
      EXPECT_EQ(states[le].D, whole.states()[e].D);
      EXPECT_EQ(states[le].eroded, bool(previous.removed[e]));
      removed += previous.removed[e];
    }
    EXPECT_EQ(piece.model().eroded_count(), removed);
    for (std::size_t n = 0; n < part.node_global.size(); ++n) {
      if (!part.owned_node[n]) continue;
      EXPECT_EQ(piece.model().nodal_masses()[n], whole.nodal_masses()[part.node_global[n]]);
    }
  }
}
