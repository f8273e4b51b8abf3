// Compiled with -fno-exceptions -fno-rtti -Wall -Wextra -Werror as C++17 and C++20: every
// public header must build so, and the kernels must run so (exit code 0 when they agree).
#include <pardyn/pardyn.hpp>

int main() {
  using namespace pardyn;
  using namespace pardyn::delta;
  const DeltaModel<float> mf;
  const DeltaModel<double> md;
  Vec3<float> tf;
  Vec3<double> td;
  const Status sf = inverse_dynamics(mf, Vec3<float>(0.05f, -0.1f, -0.85f), Vec3<float>(0.3f, -0.2f, 0.5f),
                                     Vec3<float>(2.f, 3.f, -4.f), tf);
  const Status sd = inverse_dynamics(md, Vec3<double>(0.05, -0.1, -0.85), Vec3<double>(0.3, -0.2, 0.5),
                                     Vec3<double>(2., 3., -4.), td);
  if (!ok(sf) || !ok(sd)) return 1;
  return (tf.cast<double>() - td).norm() < 1e-3 * td.norm() ? 0 : 2;
}
