// make_model: the physics model a case asks for.
#include "core/error.hpp"
#include "run/driver.hpp"

#include <fmt/format.h>

namespace shockfrac::run {

std::unique_ptr<PhysicsModel> make_model(const io::CaseOptions& options) {
  throw InputError(fmt::format("case '{}': the solvers are not built into this version yet", options.name));
}

} // namespace shockfrac::run
