// Point location in a solid mesh (uniform bins over element bounding boxes) for probes.
#pragma once

#include "solid/mesh.hpp"

#include <optional>

namespace shockfrac::solid {

class PointLocator {
public:
  explicit PointLocator(const Mesh& mesh);

  struct Hit {
    std::uint32_t element = 0;
    std::array<double, 4> shape{}; // the element's shape functions at the point
  };
  /// The element containing x (mesh frame: axisymmetric (x, r, 0), 1D (x, 0, 0)), or nullopt.
  std::optional<Hit> locate(const std::array<double, 3>& x) const;

private:
  const Mesh* mesh_;
  int dim_ = 3;
  std::array<double, 3> lo_{}, cell_{};
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::uint32_t> start_, items_; // CSR: bin -> elements
  std::optional<std::array<double, 4>> shape(std::uint32_t e, const std::array<double, 3>& x) const;
};

} // namespace shockfrac::solid
