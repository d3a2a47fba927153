// The byte strings of piece_bytes.hpp: each part listed once for both directions.
#include "solid/piece_bytes.hpp"

#include "core/state_archive.hpp"

namespace shockfrac::solid {
namespace {

template <class Io, class M>
void visit_mesh(Io& io, M& m) {
  io.field("geometry", m.geometry);
  io.field("type", m.type);
  io.field("nodes", m.nodes);
  io.field("connectivity", m.connectivity);
  io.field("faces", m.faces);
  io.field("adjacency", m.adjacency);
  io.field("reoriented", m.reoriented);
  io.field("symmetry", m.symmetry);
}

template <class Io, class P>
void visit_piece(Io& io, P& in) {
  auto& part = in.part;
  auto mesh = io.nested("mesh");
  visit_mesh(mesh, part.mesh);
  io.field("rank", part.rank);
  io.field("element_global", part.element_global);
  io.field("node_global", part.node_global);
  io.field("owned_element", part.owned_element);
  io.field("owned_node", part.owned_node);
  std::uint64_t links = part.links.size();
  io.field("links", links);
  if constexpr (Io::loading) part.links.resize(links);
  for (std::size_t i = 0; i < part.links.size(); ++i) {
    auto& l = part.links[i];
    auto link = io.nested("link." + std::to_string(i));
    link.field("rank", l.rank);
    link.field("send_nodes", l.send_nodes);
    link.field("receive_nodes", l.receive_nodes);
    link.field("send_elements", l.send_elements);
    link.field("receive_elements", l.receive_elements);
  }
  io.field("critical_dt", in.critical_dt);
  io.field("h_min", in.h_min);
  io.field("viscous_xi", in.viscous_xi);
  io.field("strength_min", in.strength_min);
  io.field("window_length", in.window_length);
  io.field("strength", in.strength);
  io.field("inherited_D", in.inherited.D);
  io.field("inherited_removed", in.inherited.removed);
}

// A value's parts as an archive's byte string, and back (visit lists the parts).
template <class T, class Visit>
std::vector<std::uint8_t> bytes_of(const T& value, const char* name, Visit visit) {
  core::StateArchive a;
  core::StateSaver io(a, name);
  visit(io, value);
  return a.to_bytes();
}

template <class T, class Visit>
T value_of(std::span<const std::uint8_t> bytes, const char* name, Visit visit) {
  const core::StateArchive a = core::StateArchive::from_bytes(bytes);
  T value;
  core::StateLoader io(a, name);
  visit(io, value);
  return value;
}

} // namespace

std::vector<std::uint8_t> to_bytes(const PieceInputs& inputs) {
  return bytes_of(inputs, "piece", [](auto& io, auto& v) { visit_piece(io, v); });
}

PieceInputs piece_inputs_from_bytes(std::span<const std::uint8_t> bytes) {
  return value_of<PieceInputs>(bytes, "piece", [](auto& io, auto& v) { visit_piece(io, v); });
}

std::vector<std::uint8_t> to_bytes(const Mesh& mesh) {
  return bytes_of(mesh, "mesh", [](auto& io, auto& v) { visit_mesh(io, v); });
}

Mesh mesh_from_bytes(std::span<const std::uint8_t> bytes) {
  return value_of<Mesh>(bytes, "mesh", [](auto& io, auto& v) { visit_mesh(io, v); });
}

} // namespace shockfrac::solid
