// Artery file round trip and refusal of inconsistent data.
#include <gtest/gtest.h>

#include <cstdio>

#include "io/artery_file.h"
#include "io/h5.h"

using namespace braid;

TEST(ArteryFile, RoundTrip) {
  ArteryData a;
  for (int i = 0; i < 5; ++i) {
    a.position.emplace_back(0, 0, 1e-3 * (i - 2));
    a.s.push_back(1e-3 * (i - 2));
    a.tangent.emplace_back(0, 0, 1);
    a.radius.push_back(2e-3 + 1e-4 * i);
  }
  a.diameter = 4e-3;
  write_artery("test_artery.h5", a);
  const ArteryData b = read_artery("test_artery.h5");
  EXPECT_EQ(b.position.size(), 5u);
  EXPECT_DOUBLE_EQ(b.s[0], -2e-3);
  EXPECT_NEAR(b.radius_at(0.5e-3), 2.25e-3, 1e-15);
  EXPECT_NEAR(b.centerline().project(Vec3(1e-4, 0, 0.3e-3)).s, 0.3e-3, 1e-15);
  std::remove("test_artery.h5");
}

TEST(ArteryFile, WrongKindRefused) {
  {
    H5Writer w("test_not_artery.h5", "stent");
    w.finish();
  }
  EXPECT_THROW(read_artery("test_not_artery.h5"), InputError);
  std::remove("test_not_artery.h5");
}
