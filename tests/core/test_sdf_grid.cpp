// SdfGrid: trilinear interpolation is exact for fields linear in x, y, z; the normal is
// the normalised gradient; the outside rule keeps the field decreasing.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/sdf_grid.h"

using namespace braid;

namespace {
SdfGrid linear_grid(const Vec3& g, Real c) {
  SdfGrid s;
  s.origin = Vec3(-1e-3, -2e-3, 0.5e-3);
  s.spacing = 0.5e-3;
  s.dims = {{5, 7, 4}};
  s.values.resize(5 * 7 * 4);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 4; ++k) s.values[s.index(i, j, k)] = g.dot(s.node(i, j, k)) + c;
  return s;
}
}  // namespace

TEST(SdfGrid, TrilinearExactForLinearField) {
  const Vec3 g = Vec3(0.3, -0.5, 0.8).normalized();
  SdfGrid s = linear_grid(g, 1e-4);
  s.validate();
  for (const Vec3& x : {Vec3(-0.7e-3, 0.1e-3, 1.1e-3), Vec3(0.9e-3, -1.9e-3, 2e-3), Vec3(0, 0, 1e-3)}) {
    ASSERT_TRUE(s.contains(x));
    Vec3 n;
    const Real v = s.value_and_normal(x, n);
    EXPECT_NEAR(v, g.dot(x) + 1e-4, 1e-15);
    EXPECT_NEAR((n - g).norm(), 0, 1e-12);
    EXPECT_NEAR(s.value(x), v, 1e-18);
  }
}

TEST(SdfGrid, OutsideRuleDecreases) {
  SdfGrid s = linear_grid(Vec3::UnitX(), 0);
  const Vec3 inside = s.upper();
  const Vec3 out = inside + Vec3(0, 2e-3, 0);
  EXPECT_FALSE(s.contains(out));
  EXPECT_NEAR(s.value(out), s.value(inside) - 2e-3, 1e-15);
  Vec3 n;
  s.value_and_normal(out, n);
  EXPECT_NEAR((n + Vec3::UnitY()).norm(), 0, 1e-12);
}

TEST(SdfGrid, ValidateRejectsBadSizes) {
  SdfGrid s = linear_grid(Vec3::UnitX(), 0);
  s.values.pop_back();
  EXPECT_THROW(s.validate(), InputError);
}
