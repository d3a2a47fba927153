// VTK XML (appended raw binary) writers.
#include "io/vtk.hpp"

#include "core/error.hpp"
#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <ostream>

namespace shockfrac::io {
namespace {

// Collects DataArray headers and their appended binary blocks.
class AppendedData {
public:
  template <class T>
  std::string array(const std::string& name, const char* vtk_type, int components,
                    std::span<const T> values) {
    std::string header = fmt::format(
        R"(<DataArray type="{}" Name="{}" NumberOfComponents="{}" format="appended" offset="{}"/>)",
        vtk_type, name, components, blob_.size());
    const std::uint64_t bytes = values.size() * sizeof(T);
    append(&bytes, sizeof bytes);
    append(values.data(), bytes);
    return header;
  }

  std::string field(const VtkField& f) {
    std::vector<float> narrowed(f.values.begin(), f.values.end());
    std::string header = array<float>(f.name, "Float32", f.components, narrowed);
    std::string names;
    for (std::size_t c = 0; c < f.component_names.size(); ++c)
      names += fmt::format(R"( ComponentName{}="{}")", c, f.component_names[c]);
    return header.insert(header.size() - 2, names); // before "/>"
  }

  /// <FieldData> with the dataset's time (ParaView's TimeValue), or nothing.
  std::string time_value(double time) {
    if (time == no_time) return "";
    const double t[1] = {time};
    std::string header = array<double>("TimeValue", "Float64", 1, std::span<const double>(t));
    header.insert(header.find(" NumberOfComponents"), R"( NumberOfTuples="1")");
    return "    <FieldData>\n      " + header + "\n    </FieldData>\n";
  }

  void write(std::ostream& out) const {
    out << "  <AppendedData encoding=\"raw\">\n_";
    out.write(blob_.data(), static_cast<std::streamsize>(blob_.size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
  }

private:
  void append(const void* data, std::size_t bytes) {
    const char* p = static_cast<const char*>(data);
    blob_.insert(blob_.end(), p, p + bytes);
  }
  std::vector<char> blob_;
};

constexpr const char* vtk_header =
    R"(<?xml version="1.0"?>)"
    "\n"
    R"(<VTKFile type="{}" version="1.0" byte_order="LittleEndian" header_type="UInt64">)"
    "\n";

std::string field_block(const char* tag, std::span<const VtkField> fields, std::size_t count,
                        AppendedData& data) {
  std::string block = fmt::format("      <{}>\n", tag);
  for (const auto& f : fields) {
    if (f.values.size() != count * static_cast<std::size_t>(f.components))
      throw Error(fmt::format("VTK field '{}' has {} values, expected {} x {}", f.name,
                              f.values.size(), count, f.components));
    block += "        " + data.field(f) + "\n";
  }
  return block + fmt::format("      </{}>\n", tag);
}

// The XML part, then the appended binary blocks, written atomically.
void write_vtk_file(const std::filesystem::path& path, const std::string& xml,
                    const AppendedData& data) {
  write_atomically(
      path,
      [&](std::ostream& out) {
        out << xml;
        data.write(out);
      },
      true);
}

} // namespace

void write_vtr(const std::filesystem::path& path, std::span<const double> x_nodes,
               std::span<const double> y_nodes, std::span<const double> z_nodes,
               std::span<const VtkField> cell_fields, double time, const VtrPiece& piece) {
  const std::size_t nx = x_nodes.size() - 1, ny = y_nodes.size() - 1, nz = z_nodes.size() - 1;
  const std::size_t cells =
      std::max<std::size_t>(nx, 1) * std::max<std::size_t>(ny, 1) * std::max<std::size_t>(nz, 1);
  AppendedData data;
  const auto& o = piece.first_node;
  std::string extent =
      fmt::format("{} {} {} {} {} {}", o[0], o[0] + nx, o[1], o[1] + ny, o[2], o[2] + nz);
  const auto& w = piece.whole_cells;
  const std::string whole = w[0] < 0 ? extent : fmt::format("0 {} 0 {} 0 {}", w[0], w[1], w[2]);
  std::string xml = fmt::format(vtk_header, "RectilinearGrid");
  xml += fmt::format("  <RectilinearGrid WholeExtent=\"{}\">\n", whole) + data.time_value(time);
  xml += fmt::format("    <Piece Extent=\"{}\">\n", extent);
  xml += field_block("CellData", cell_fields, cells, data);
  xml += "      <Coordinates>\n";
  xml += "        " + data.array<double>("x", "Float64", 1, x_nodes) + "\n";
  xml += "        " + data.array<double>("y", "Float64", 1, y_nodes) + "\n";
  xml += "        " + data.array<double>("z", "Float64", 1, z_nodes) + "\n";
  xml += "      </Coordinates>\n    </Piece>\n  </RectilinearGrid>\n";
  write_vtk_file(path, xml, data);
}

void write_vtu(const std::filesystem::path& path, const VtuMesh& mesh,
               std::span<const VtkField> point_fields, std::span<const VtkField> cell_fields,
               double time) {
  const std::size_t points = mesh.points.size() / 3, cells = mesh.types.size();
  if (mesh.offsets.size() != cells)
    throw Error(fmt::format("VTU mesh: {} offsets for {} cells", mesh.offsets.size(), cells));
  AppendedData data;
  std::string xml = fmt::format(vtk_header, "UnstructuredGrid");
  xml += "  <UnstructuredGrid>\n" + data.time_value(time);
  xml += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points, cells);
  xml += field_block("PointData", point_fields, points, data);
  xml += field_block("CellData", cell_fields, cells, data);
  xml += "      <Points>\n        " + data.array<double>("Points", "Float64", 3, mesh.points) +
         "\n      </Points>\n      <Cells>\n";
  xml +=
      "        " + data.array<std::int64_t>("connectivity", "Int64", 1, mesh.connectivity) + "\n";
  xml += "        " + data.array<std::int64_t>("offsets", "Int64", 1, mesh.offsets) + "\n";
  xml += "        " + data.array<std::uint8_t>("types", "UInt8", 1, mesh.types) + "\n";
  xml += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  write_vtk_file(path, xml, data);
}

namespace {

// The declarations of a parallel file's data arrays (values live in the pieces).
std::string parallel_arrays(const char* block, std::span<const VtkField> fields) {
  std::string xml = fmt::format("    <{}>\n", block);
  for (const auto& f : fields) {
    std::string names;
    for (std::size_t c = 0; c < f.component_names.size(); ++c)
      names += fmt::format(R"( ComponentName{}="{}")", c, f.component_names[c]);
    xml += fmt::format(
        "      <PDataArray type=\"Float32\" Name=\"{}\" NumberOfComponents=\"{}\"{}/>\n", f.name,
        f.components, names);
  }
  return xml + fmt::format("    </{}>\n", block);
}

} // namespace

void write_pvtr(const std::filesystem::path& path, const std::array<int, 3>& whole_cells,
                std::span<const VtkField> fields, std::span<const PvtrPieceFile> pieces) {
  std::string xml = fmt::format(vtk_header, "PRectilinearGrid") +
                    fmt::format("  <PRectilinearGrid WholeExtent=\"0 {} 0 {} 0 {}\" "
                                "GhostLevel=\"0\">\n",
                                whole_cells[0], whole_cells[1], whole_cells[2]);
  xml += parallel_arrays("PCellData", fields) + "    <PCoordinates>\n";
  for (const char* axis : {"x", "y", "z"})
    xml += fmt::format("      <PDataArray type=\"Float64\" Name=\"{}\"/>\n", axis);
  xml += "    </PCoordinates>\n";
  for (const auto& p : pieces)
    xml += fmt::format("    <Piece Extent=\"{} {} {} {} {} {}\" Source=\"{}\"/>\n", p.first[0],
                       p.last[0], p.first[1], p.last[1], p.first[2], p.last[2], p.file);
  xml += "  </PRectilinearGrid>\n</VTKFile>\n";
  write_text_atomically(path, xml);
}

void write_pvtu(const std::filesystem::path& path, std::span<const VtkField> point_fields,
                std::span<const VtkField> cell_fields, std::span<const std::string> pieces) {
  std::string xml =
      fmt::format(vtk_header, "PUnstructuredGrid") + "  <PUnstructuredGrid GhostLevel=\"0\">\n" +
      parallel_arrays("PPointData", point_fields) + parallel_arrays("PCellData", cell_fields) +
      "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" "
      "NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const auto& file : pieces) xml += fmt::format("    <Piece Source=\"{}\"/>\n", file);
  xml += "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_text_atomically(path, xml);
}

PvdCollection::PvdCollection(std::filesystem::path path) : path_(std::move(path)) {}

void PvdCollection::add(double time, const std::string& file) {
  entries_.push_back({time, file});
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries_)
    xml += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, e.file);
  xml += "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path_, xml);
}

} // namespace shockfrac::io
