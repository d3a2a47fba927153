// sigma_1 of a block of tensors (principal_stress.hpp): the scalar form over the lanes.
#include "solid/principal_stress.hpp"

namespace shockfrac::solid {

void max_principal(const StressBlock& s, std::array<double, max_principal_block>& sigma1) {
  const double *xx = s[0].data(), *yy = s[1].data(), *zz = s[2].data();
  const double *xy = s[3].data(), *yz = s[4].data(), *xz = s[5].data();
  double* out = sigma1.data();
  for (int i = 0; i < max_principal_block; ++i)
    out[i] = max_principal(Sym6{xx[i], yy[i], zz[i], xy[i], yz[i], xz[i]});
}

} // namespace shockfrac::solid
