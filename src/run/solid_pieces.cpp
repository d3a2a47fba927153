// write_solid_pieces (solid_pieces.hpp).
#include "run/solid_pieces.hpp"

#include "run/solid_run.hpp"

#include <fmt/format.h>

namespace shockfrac::run {

WrittenField write_solid_pieces(const DistributedSolid& solid, const std::filesystem::path& dir,
                                int index, const std::vector<std::string>& only) {
  const solid::SolidModel& piece = solid.piece().model();
  const solid::SolidFields owned =
      solid::restrict_to_cells(piece.fields(), solid.piece().part().owned_element);
  const auto piece_name = [&](int r) { return fmt::format("solid_{:04d}_r{}.vtu", index, r); };
  const par::Communicator& comm = solid.comm();
  write_solid_vtu(owned, piece.geometry(), piece.time(), dir / piece_name(comm.rank()), only);
  const std::string name = fmt::format("solid_{:04d}.pvtu", index);
  if (comm.root()) {
    std::vector<std::string> pieces;
    for (int r = 0; r < comm.size(); ++r) pieces.push_back(piece_name(r));
    const SolidVtkFields fields = solid_vtk_fields(owned, piece.geometry(), only);
    io::write_pvtu(dir / name, fields.points, fields.cells, pieces);
  }
  comm.barrier(); // the .pvtu names complete pieces once every rank is here
  return {"solid", name};
}

} // namespace shockfrac::run
