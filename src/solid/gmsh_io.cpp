// Gmsh .msh 4.1 reading and writing and the 3D cylinder slice, through the Gmsh C++ API.
#include "solid/gmsh_io.hpp"

#include "core/error.hpp"
#include "solid/gmsh_session.hpp"
#include "solid/mesh_generation.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gmsh.h>
#include <map>
#include <omp.h>
#include <set>

namespace shockfrac::solid {

namespace detail {

namespace {
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}
} // namespace

GmshSession::GmshSession() : lock_(gmsh_mutex()), omp_threads_(omp_get_max_threads()) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::logger::start();
}

GmshSession::~GmshSession() {
  try {
    gmsh::logger::stop();
    gmsh::finalize();
  } catch (...) {
  }
  omp_set_num_threads(omp_threads_);
}

std::string GmshSession::last_error() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e;
}

} // namespace detail

namespace {

constexpr int gmsh_line = 1, gmsh_triangle = 2, gmsh_tet = 4;

using Key = std::array<std::uint32_t, 3>;

Key sorted_key(std::array<std::uint32_t, 3> k, int n) {
  for (int a = n; a < 3; ++a) k[a] = UINT32_MAX;
  std::sort(k.begin(), k.end());
  return k;
}

/// Nodes and elements of type `etype` (all entities of dimension dim), node tags -> indices.
struct RawMesh {
  static constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::uint32_t> of_tag; // Gmsh node tag -> node index, or none
  std::vector<std::uint32_t> elements;
  std::uint32_t index(std::size_t tag) const { return tag < of_tag.size() ? of_tag[tag] : none; }
};

// The elements of type `etype` and their nodes, numbered in order of first use. The tag tables
// are dense vectors (a tree of 10^6 tags cost minutes at 4 million tetrahedra); sparse tags are
// renumbered by Gmsh first. `source` names the mesh in errors.
RawMesh raw_mesh(int etype, const std::string& source) {
  RawMesh raw;
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, false, false);
  const auto max_tag = [&] {
    return tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
  };
  if (max_tag() > 2 * tags.size() + 1024) {
    gmsh::model::mesh::renumberNodes();
    gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, false, false);
  }
  std::vector<std::size_t> position(max_tag() + 1, SIZE_MAX);
  for (std::size_t i = 0; i < tags.size(); ++i) position[tags[i]] = i;
  std::vector<std::size_t> etags, enodes;
  gmsh::model::mesh::getElementsByType(etype, etags, enodes, -1);
  raw.of_tag.assign(position.size(), RawMesh::none);
  raw.elements.reserve(enodes.size());
  for (const std::size_t tag : enodes) {
    if (tag >= position.size() || position[tag] == SIZE_MAX)
      throw InputError(
          fmt::format("{}: an element names node {}, which the mesh does not have", source, tag));
    std::uint32_t& k = raw.of_tag[tag];
    if (k == RawMesh::none) {
      k = static_cast<std::uint32_t>(raw.nodes.size());
      const std::size_t p = position[tag];
      raw.nodes.push_back({coords[3 * p], coords[3 * p + 1], coords[3 * p + 2]});
    }
    raw.elements.push_back(k);
  }
  return raw;
}

std::string gmsh_message(const std::string& what) {
  const auto e = detail::GmshSession::last_error();
  return e.empty() ? what : what + " (" + e + ")";
}

// The quality options of every mesh made here at solid.h (docs/model.md 7.4, "Mesh quality"): five
// smoothing passes of the surface mesh, then Gmsh's tetrahedron optimiser on every element of
// quality below 0.5 (its default 0.3). The smallest altitude, which sets the solid's stable step,
// rises from 0.24 h to 0.30 h at h = 0.1 mm; on one thread the mesh is the same on every run.
void set_quality_options() {
  gmsh::option::setNumber("Mesh.Smoothing", 5);
  gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.5);
}

} // namespace

Mesh gmsh_cylinder_slice(double length, double radius, double h) {
  detail::GmshSession session;
  Mesh m;
  m.geometry = Geometry::three_d;
  m.type = ElementType::tet4;
  try {
    gmsh::model::add("cylinder_slice");
    const int cyl = gmsh::model::occ::addCylinder(0, 0, 0, length, 0, 0, radius);
    const int box = gmsh::model::occ::addBox(0, 0, 0, length, radius, radius);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> out_map;
    gmsh::model::occ::intersect({{3, cyl}}, {{3, box}}, out, out_map);
    gmsh::model::occ::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    set_quality_options();
    gmsh::model::mesh::generate(3);
    auto raw = raw_mesh(gmsh_tet, "the generated cylinder slice");
    m.nodes = std::move(raw.nodes);
    m.connectivity = std::move(raw.elements);
  } catch (const std::exception& e) {
    throw InputError(gmsh_message(fmt::format("solid: Gmsh failed to mesh the cylinder slice "
                                              "(L = {} m, r = {} m, h = {} m): {}",
                                              length, radius, h, e.what())));
  } catch (...) {
    throw InputError(gmsh_message("solid: Gmsh failed to mesh the cylinder slice"));
  }
  for (std::size_t e = 0; e < m.elements(); ++e)
    if (signed_measure(m, e) < 0.0) std::swap(m.connectivity[4 * e + 2], m.connectivity[4 * e + 3]);
  check_elements(m, "solid: generated cylinder slice");
  reorder_for_locality(m);
  build_adjacency(m);
  tag_cylinder_faces(m, length, radius);
  return m;
}

namespace {

/// A .geo (geometry only, or one that meshes itself) is meshed here at size h: the size options
/// replace the points' own sizes, and any mesh the file made is regenerated.
void mesh_geometry_file(const std::string& src, int dim, double h) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw InputError(
        fmt::format("solid.h: {} m is not a positive element size for meshing '{}'", h, src));
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * h);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  set_quality_options();
  gmsh::model::mesh::clear();
  gmsh::model::mesh::generate(dim);
}

/// Swaps two nodes of every negatively oriented element (Gmsh promises no orientation); returns
/// how many. Degenerate elements are left for check_elements to refuse.
std::size_t reorient_elements(Mesh& m) {
  std::size_t count = 0;
  const int npe = nodes_per_element(m.type);
  double scale = 0.0;
  for (std::size_t e = 0; e < m.elements(); ++e)
    scale = std::max(scale, std::abs(signed_measure(m, e)));
  for (std::size_t e = 0; e < m.elements(); ++e)
    if (signed_measure(m, e) < -1e-12 * scale) {
      std::swap(m.connectivity[npe * e + npe - 2], m.connectivity[npe * e + npe - 1]);
      ++count;
    }
  return count;
}

} // namespace

std::array<Vec3, 2> file_bounding_box(const std::filesystem::path& path) {
  detail::GmshSession session;
  std::array<Vec3, 2> box{};
  try {
    gmsh::open(path.string());
    std::vector<std::size_t> tags;
    std::vector<double> xyz, uvw;
    gmsh::model::mesh::getNodes(tags, xyz, uvw);
    if (xyz.empty()) { // a .geo: its surfaces meshed coarsely (OCC's own bounds are loose)
      double lo[3], hi[3];
      gmsh::model::getBoundingBox(-1, -1, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
      const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) / 40.0;
      gmsh::option::setNumber("Mesh.MeshSizeMax", size);
      gmsh::option::setNumber("Mesh.MeshSizeMin", 0.5 * size);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::model::mesh::generate(2);
      gmsh::model::mesh::getNodes(tags, xyz, uvw);
    }
    box = {Vec3{HUGE_VAL, HUGE_VAL, HUGE_VAL}, Vec3{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
      for (int k = 0; k < 3; ++k)
        box[0][k] = std::min(box[0][k], xyz[i + k]), box[1][k] = std::max(box[1][k], xyz[i + k]);
  } catch (...) {
    throw InputError(
        gmsh_message(fmt::format("solid.body.file: Gmsh cannot open '{}'", path.string())));
  }
  if (!(box[0][0] <= box[1][0]))
    throw InputError(
        fmt::format("solid.body.file: '{}' holds no nodes or surfaces", path.string()));
  return box;
}

bool is_geometry_file(const std::filesystem::path& path) {
  return path.extension() == ".geo";
}

Mesh read_msh(const std::filesystem::path& path, Geometry geometry, double h,
              SymmetryPlanes symmetry) {
  const std::string src = path.string();
  if (geometry != Geometry::three_d && geometry != Geometry::axisymmetric)
    throw InputError(fmt::format("{}: Gmsh meshes are read for the 3d or axisymmetric geometry, "
                                 "not {}",
                                 src, to_string(geometry)));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IOError(fmt::format("solid.body.file: cannot open '{}' for reading: {}", src,
                              ec ? ec.message() : "no such regular file"));
  const bool three_d = geometry == Geometry::three_d;
  const int dim = three_d ? 3 : 2;
  const int npf = three_d ? 3 : 2;

  detail::GmshSession session;
  Mesh m;
  m.geometry = geometry;
  m.type = three_d ? ElementType::tet4 : ElementType::tri3;
  m.symmetry = symmetry;
  std::map<Key, FaceTag> tagged;
  std::set<FaceTag> present;
  RawMesh raw;
  try {
    gmsh::open(src);
    if (is_geometry_file(path)) mesh_geometry_file(src, dim, h);
    raw = raw_mesh(three_d ? gmsh_tet : gmsh_triangle, src);
    std::vector<int> types;
    gmsh::model::mesh::getElementTypes(types, dim, -1);
    for (int t : types)
      if (t != (three_d ? gmsh_tet : gmsh_triangle)) {
        std::string name;
        int d = 0, order = 0, nn = 0, np = 0;
        std::vector<double> lc;
        gmsh::model::mesh::getElementProperties(t, name, d, order, nn, lc, np);
        throw InputError(fmt::format("{}: element type '{}' is not supported; the {} solid needs "
                                     "linear {}",
                                     src, name, to_string(geometry),
                                     three_d ? "tetrahedra" : "triangles"));
      }
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, dim - 1);
    for (const auto& [gdim, gtag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(gdim, gtag, name);
      const auto tag = parse_face_tag(name);
      if (!tag || *tag == FaceTag::exposed || (three_d && *tag == FaceTag::axis) ||
          (!three_d && (*tag == FaceTag::symmetry_y || *tag == FaceTag::symmetry_z)))
        throw InputError(fmt::format(
            "{}: physical group '{}' (dimension {}) is not a boundary name; expected wetted, "
            "proximal, distal, lateral and {}",
            src, name, gdim, three_d ? "symmetry_y, symmetry_z" : "axis"));
      if ((*tag == FaceTag::symmetry_y && !symmetry.y) ||
          (*tag == FaceTag::symmetry_z && !symmetry.z))
        throw InputError(fmt::format("{}: physical group '{}' names a symmetry plane that the "
                                     "domain does not have (fluid.grid.symmetry: {}); mesh the "
                                     "whole body across it or add the plane",
                                     src, name, to_string(symmetry)));
      present.insert(*tag);
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(gdim, gtag, entities);
      for (int ent : entities) {
        std::vector<std::size_t> ftags, fnodes;
        gmsh::model::mesh::getElementsByType(three_d ? gmsh_triangle : gmsh_line, ftags, fnodes,
                                             ent);
        for (std::size_t i = 0; i + npf <= fnodes.size(); i += npf) {
          Key k{UINT32_MAX, UINT32_MAX, UINT32_MAX};
          for (int a = 0; a < npf; ++a) {
            k[a] = raw.index(fnodes[i + a]);
            if (k[a] == RawMesh::none)
              throw InputError(fmt::format("{}: a face of group '{}' has a node that belongs to "
                                           "no {} element",
                                           src, name, three_d ? "tetrahedral" : "triangular"));
          }
          k = sorted_key(k, npf);
          auto [pos, inserted] = tagged.try_emplace(k, *tag);
          if (!inserted && pos->second != *tag) {
            if (!is_wetted(pos->second) || !is_wetted(*tag))
              throw InputError(fmt::format("{}: a face is both in '{}' and '{}'", src,
                                           to_string(pos->second), name));
            if (pos->second == FaceTag::wetted) pos->second = *tag;
          }
        }
      }
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(gmsh_message(fmt::format("{}: Gmsh cannot read the mesh: {}", src, e.what())));
  } catch (...) {
    throw InputError(gmsh_message(fmt::format("{}: Gmsh cannot read the mesh", src)));
  }
  if (raw.elements.empty())
    throw InputError(
        fmt::format("{}: no {} in the file", src, three_d ? "tetrahedra" : "triangles"));
  const bool any_wetted = present.count(FaceTag::wetted) || present.count(FaceTag::proximal) ||
                          present.count(FaceTag::distal) || present.count(FaceTag::lateral);
  if (!any_wetted)
    throw InputError(fmt::format("{}: no physical group names the wetted boundary (wetted, "
                                 "proximal, distal or lateral)",
                                 src));
  std::vector<FaceTag> needed;
  if (!three_d) needed.push_back(FaceTag::axis);
  if (three_d && symmetry.y) needed.push_back(FaceTag::symmetry_y);
  if (three_d && symmetry.z) needed.push_back(FaceTag::symmetry_z);
  for (auto need : needed)
    if (!present.count(need))
      throw InputError(fmt::format(
          "{}: the physical group '{}' is missing: the {} body needs its {} tagged", src,
          to_string(need), to_string(geometry),
          !three_d
              ? std::string("axis r = 0")
              : fmt::format("symmetry planes (fluid.grid.symmetry: {})", to_string(symmetry))));
  m.nodes = std::move(raw.nodes);
  m.connectivity = std::move(raw.elements);
  m.reoriented = reorient_elements(m);
  double size = 0.0;
  for (const auto& x : m.nodes)
    size = std::max({size, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
  const double tol = 1e-7 * size;
  if (!three_d)
    for (const auto& x : m.nodes)
      if (x[1] < -tol || std::abs(x[2]) > tol)
        throw InputError(fmt::format("{}: axisymmetric meshes lie in the (x, r) half plane y >= 0, "
                                     "z = 0; node at ({}, {}, {})",
                                     src, x[0], x[1], x[2]));
  check_elements(m, src);
  const auto new_index = reorder_for_locality(m);
  std::map<Key, FaceTag> renumbered;
  for (const auto& [k, t] : tagged) {
    Key n = k;
    for (int a = 0; a < npf; ++a) n[a] = new_index[k[a]];
    renumbered[sorted_key(n, npf)] = t;
  }
  build_adjacency(m);
  std::size_t untagged = 0;
  for (auto& f : m.faces) {
    const auto it = renumbered.find(sorted_key(f.nodes, npf));
    if (it == renumbered.end()) {
      ++untagged;
      continue;
    }
    f.tag = it->second;
    const int coord = f.tag == FaceTag::symmetry_z ? 2 : 1;
    if (!is_wetted(f.tag))
      for (int a = 0; a < npf; ++a)
        if (std::abs(m.nodes[f.nodes[a]][coord]) > tol)
          throw InputError(fmt::format("{}: a face of group '{}' is not on its plane ({} = 0): "
                                       "node at ({}, {}, {})",
                                       src, to_string(f.tag), coord == 2 ? "z" : "y",
                                       m.nodes[f.nodes[a]][0], m.nodes[f.nodes[a]][1],
                                       m.nodes[f.nodes[a]][2]));
  }
  if (untagged > 0)
    throw InputError(fmt::format("{}: {} of {} boundary faces are in no physical group; tag every "
                                 "boundary as wetted (or proximal/distal/lateral) or {}",
                                 src, untagged, m.faces.size(),
                                 three_d ? "symmetry_y/symmetry_z" : "axis"));
  return m;
}

void write_msh(const Mesh& mesh, const std::filesystem::path& path) {
  if (mesh.type == ElementType::bar2)
    throw InputError("solid: 1D bar meshes are not written as .msh");
  const bool three_d = mesh.type == ElementType::tet4;
  const int dim = three_d ? 3 : 2;
  const int npe = nodes_per_element(mesh.type), npf = nodes_per_face(mesh.type);
  detail::GmshSession session;
  try {
    gmsh::model::add("shockfrac_solid");
    const int body = gmsh::model::addDiscreteEntity(dim);
    std::vector<std::size_t> ntags(mesh.nodes.size());
    std::vector<double> coords;
    coords.reserve(3 * mesh.nodes.size());
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
      ntags[i] = i + 1;
      coords.insert(coords.end(), mesh.nodes[i].begin(), mesh.nodes[i].end());
    }
    gmsh::model::mesh::addNodes(dim, body, ntags, coords);
    std::vector<std::size_t> etags(mesh.elements()), enodes;
    enodes.reserve(mesh.connectivity.size());
    for (std::size_t e = 0; e < mesh.elements(); ++e) {
      etags[e] = e + 1;
      for (int a = 0; a < npe; ++a) enodes.push_back(mesh.node(e, a) + 1);
    }
    gmsh::model::mesh::addElementsByType(body, three_d ? gmsh_tet : gmsh_triangle, etags, enodes);
    gmsh::model::setPhysicalName(dim, gmsh::model::addPhysicalGroup(dim, {body}), "body");
    std::size_t next = mesh.elements() + 1;
    std::map<FaceTag, std::vector<std::size_t>> by_tag;
    for (const auto& f : mesh.faces)
      for (int a = 0; a < npf; ++a) by_tag[f.tag].push_back(f.nodes[a] + 1);
    for (const auto& [tag, nodes] : by_tag) {
      const int ent = gmsh::model::addDiscreteEntity(dim - 1);
      std::vector<std::size_t> ftags(nodes.size() / npf);
      for (auto& t : ftags) t = next++;
      gmsh::model::mesh::addElementsByType(ent, three_d ? gmsh_triangle : gmsh_line, ftags, nodes);
      const auto name =
          tag == FaceTag::exposed ? std::string("wetted") : std::string(to_string(tag));
      gmsh::model::setPhysicalName(dim - 1, gmsh::model::addPhysicalGroup(dim - 1, {ent}), name);
    }
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::option::setNumber("Mesh.SaveAll", 0);
    gmsh::write(path.string());
  } catch (const std::exception& e) {
    throw InputError(
        gmsh_message(fmt::format("{}: Gmsh cannot write the mesh: {}", path.string(), e.what())));
  } catch (...) {
    throw InputError(gmsh_message(fmt::format("{}: Gmsh cannot write the mesh", path.string())));
  }
}

} // namespace shockfrac::solid
