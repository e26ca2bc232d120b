#include <numbers>

#include "sky/lighting.h"

namespace sky {

glm::dvec3 SkyAmbient::irradiance(const glm::dvec3& n) const {
  // E(n) = sum_k A_l c_k Y_k(n), A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4 (Ramamoorthi and
  // Hanrahan 2001), Y_k in sky/lighting.h's order.
  constexpr double pi = std::numbers::pi;
  const double a0 = pi, a1 = 2.0 * pi / 3.0, a2 = pi / 4.0;
  const double y[9] = {0.282095,
                       0.488603 * n.y,
                       0.488603 * n.z,
                       0.488603 * n.x,
                       1.092548 * n.x * n.y,
                       1.092548 * n.y * n.z,
                       0.315392 * (3.0 * n.z * n.z - 1.0),
                       1.092548 * n.x * n.z,
                       0.546274 * (n.x * n.x - n.y * n.y)};
  const double a[9] = {a0, a1, a1, a1, a2, a2, a2, a2, a2};
  glm::dvec3 e(0.0);
  for (size_t k = 0; k < 9; ++k) e += a[k] * y[k] * sh[k];
  return e;
}

}  // namespace sky
