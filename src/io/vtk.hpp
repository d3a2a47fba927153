// VTK XML writers for ParaView: rectilinear grids (.vtr, fluid), unstructured grids (.vtu, solid)
// and time collections (.pvd). Binary appended data, little endian, UInt64 headers; the dataset's
// simulated time as TimeValue field data.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace shockfrac::io {

/// A named field: `components` values per point or cell, interleaved. Stored as Float32.
/// `component_names` (optional) label the components in ParaView (ComponentName attributes).
struct VtkField {
  std::string name;
  int components = 1;
  std::span<const double> values;
  std::vector<std::string> component_names{};
};

/// No time: the file carries no TimeValue field data.
inline constexpr double no_time = -1e300;

/// A piece of a larger rectilinear grid (write_pvtr): the global index of its first node per
/// axis and the whole grid's cells per axis (negative: the piece is the whole grid).
struct VtrPiece {
  std::array<int, 3> first_node{0, 0, 0};
  std::array<int, 3> whole_cells{-1, -1, -1};
};

/// Rectilinear grid with node coordinates per axis (sizes nx+1, ny+1, nz+1; an unused axis gets
/// one node at 0) and cell fields in x-fastest order.
void write_vtr(const std::filesystem::path& path, std::span<const double> x_nodes,
               std::span<const double> y_nodes, std::span<const double> z_nodes,
               std::span<const VtkField> cell_fields, double time = no_time,
               const VtrPiece& piece = {});

/// A .pvtr file: the whole grid as the union of .vtr pieces (design.md 6; ParaView opens it as
/// one dataset). `fields` name the cell fields of the pieces (their values are not used);
/// piece r covers nodes [first[a], last[a]] per axis and is the file `files[r]` (relative).
struct PvtrPieceFile {
  std::array<int, 3> first{0, 0, 0}, last{0, 0, 0};
  std::string file;
};
void write_pvtr(const std::filesystem::path& path, const std::array<int, 3>& whole_cells,
                std::span<const VtkField> fields, std::span<const PvtrPieceFile> pieces);

/// Unstructured grid: points as xyz triples; cells as connectivity + end offsets + VTK cell types
/// (5 triangle, 9 quad, 10 tetra).
struct VtuMesh {
  std::span<const double> points;
  std::span<const std::int64_t> connectivity;
  std::span<const std::int64_t> offsets;
  std::span<const std::uint8_t> types;
};

void write_vtu(const std::filesystem::path& path, const VtuMesh& mesh,
               std::span<const VtkField> point_fields, std::span<const VtkField> cell_fields,
               double time = no_time);

/// A .pvtu file: an unstructured grid as the union of .vtu pieces (`pieces`: their files,
/// relative), whose point and cell fields `point_fields` and `cell_fields` name.
void write_pvtu(const std::filesystem::path& path, std::span<const VtkField> point_fields,
                std::span<const VtkField> cell_fields, std::span<const std::string> pieces);

/// A .pvd collection rewritten (atomically) every time a dataset is added.
class PvdCollection {
public:
  explicit PvdCollection(std::filesystem::path path);
  /// `file` relative to the .pvd's folder.
  void add(double time, const std::string& file);
  std::size_t size() const { return entries_.size(); }

private:
  struct Entry {
    double time;
    std::string file;
  };
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

} // namespace shockfrac::io
