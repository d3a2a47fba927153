// make_model: the physics model a case asks for.
#include "core/error.hpp"
#include "run/coupled_model.hpp"
#include "run/driver.hpp"
#include "run/fluid_model.hpp"
#include "run/partitioned_solid_run.hpp"
#include "run/solid_run.hpp"

#include <fmt/format.h>

namespace shockfrac::run {

std::unique_ptr<PhysicsModel> make_model(const io::CaseOptions& options,
                                         const solid::DamageHistory* carried) {
  if (options.has_fluid && !options.solid) return std::make_unique<FluidModel>(options);
  if (!options.has_fluid && options.solid) {
    if (par::Communicator::world().size() > 1) // design.md 6: the partitioned solid
      return std::make_unique<PartitionedSolidRun>(options, carried);
    return std::make_unique<SolidRun>(options, carried);
  }
  if (options.has_fluid && options.solid) return std::make_unique<CoupledModel>(options, carried);
  throw InputError(
      fmt::format("case '{}': nothing to simulate (no fluid and no solid)", options.name));
}

} // namespace shockfrac::run
