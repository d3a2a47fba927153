// `shockfrac mesh CASE --out mesh.vtu`: build (or read) the case's solid mesh and write it with
// its boundary-face tags, element quality and volume for inspection in ParaView.
#include "commands.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "io/vtk.hpp"
#include "solid/solid_model.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace shockfrac::app {

namespace {

void write_mesh(const std::string& case_file, const std::vector<std::string>& set,
                const std::string& out) {
  const io::CaseOptions options = io::load_case(case_file, set);
  if (!options.solid) throw InputError(case_file + ": the case has no solid block");
  const solid::SolidModel model(*options.solid, options.geometry);
  const auto& mesh = model.mesh();
  const int npe = solid::nodes_per_element(mesh.type), npf = solid::nodes_per_face(mesh.type);
  const std::uint8_t cell_type =
      mesh.type == solid::ElementType::tet4 ? 10 : (mesh.type == solid::ElementType::tri3 ? 5 : 3);
  const std::uint8_t face_type =
      mesh.type == solid::ElementType::tet4 ? 5 : (mesh.type == solid::ElementType::tri3 ? 3 : 1);

  std::vector<double> points;
  for (const auto& x : mesh.nodes) points.insert(points.end(), x.begin(), x.end());
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  std::vector<double> tag, quality, measure;
  for (std::size_t e = 0; e < mesh.elements(); ++e) {
    for (int a = 0; a < npe; ++a) conn.push_back(mesh.node(e, a));
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
    types.push_back(cell_type);
    tag.push_back(-1.0);
    quality.push_back(solid::element_quality(mesh, e));
    measure.push_back(model.element_volume(e));
  }
  std::map<solid::FaceTag, std::size_t> counts;
  for (const auto& f : mesh.faces) {
    for (int a = 0; a < npf; ++a) conn.push_back(f.nodes[a]);
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
    types.push_back(face_type);
    tag.push_back(static_cast<double>(f.tag));
    quality.push_back(1.0);
    measure.push_back(solid::face_area(mesh, f.nodes));
    ++counts[f.tag];
  }
  const io::VtkField cells[] = {
      {"face_tag", 1, tag}, {"quality", 1, quality}, {"volume", 1, measure}};
  io::write_vtu(out, {points, conn, offsets, types}, {}, cells);

  const double qmin = *std::min_element(quality.begin(), quality.begin() + mesh.elements());
  std::printf("solid mesh (%s): %zu nodes, %zu elements, body volume %.6g m^3 (full body)\n",
              std::string(to_string(options.geometry)).c_str(), model.nodes(), model.elements(),
              model.volume());
  std::printf("  element quality min %.3f; smallest element %.4g m; stable dt %.4g s (C_L %.1f "
              "m/s)\n",
              qmin, model.min_element_size(), model.stable_dt(), model.material().C_L());
  std::printf("  boundary faces (cell data face_tag; elements have -1):");
  for (const auto& [t, n] : counts)
    std::printf(" %s=%d: %zu", std::string(solid::to_string(t)).c_str(), static_cast<int>(t), n);
  std::printf("\nwrote %s\n", out.c_str());
}

} // namespace

void add_mesh_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("mesh", "Write the solid mesh with face tags, quality and volume");
  auto case_file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("mesh.vtu");
  auto set = std::make_shared<std::vector<std::string>>();
  cmd->add_option("case", *case_file, "Case file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Output .vtu file");
  cmd->add_option("--set", *set, "Override a case key: key.path=value (repeatable)");
  cmd->callback([case_file, out, set] { write_mesh(*case_file, *set, *out); });
}

} // namespace shockfrac::app
