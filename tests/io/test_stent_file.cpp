// Stent file round trip and refusal of inconsistent files.
#include <gtest/gtest.h>

#include <cstdio>

#include "io/h5.h"
#include "io/stent_file.h"

using namespace braid;

namespace {
StentData small_stent() {
  BraidParams p;
  p.n_wires = 8;
  p.element_length = 1e-3;
  StentData s;
  s.geometry = braided_stent(p);
  s.n_wires = p.n_wires;
  s.wire_diameter = p.wire_diameter;
  s.youngs_modulus = 225e9;
  s.shear_modulus = 98e9;
  s.density = 9130;
  s.outer_diameter = p.outer_diameter;
  s.length = p.length;
  s.braid_angle = p.braid_angle;
  s.undulation = p.undulation;
  s.pattern = to_string(p.pattern);
  s.source_config = "kind: stent\n";
  return s;
}
}  // namespace

TEST(StentFile, RoundTrip) {
  const StentData s = small_stent();
  write_stent("test_stent_rt.h5", s);
  const StentData r = read_stent("test_stent_rt.h5");
  const BraidGeometry &a = s.geometry, &b = r.geometry;
  ASSERT_EQ(a.position.size(), b.position.size());
  for (size_t n = 0; n < a.position.size(); ++n) {
    EXPECT_EQ(a.position[n], b.position[n]);
    EXPECT_EQ(a.triad[n], b.triad[n]);
    EXPECT_EQ(a.ref_triad[n], b.ref_triad[n]);
    EXPECT_EQ(a.node_wire[n], b.node_wire[n]);
  }
  EXPECT_EQ(a.element_nodes, b.element_nodes);
  EXPECT_EQ(a.rest_length, b.rest_length);
  EXPECT_EQ(a.kappa0[3], b.kappa0[3]);
  EXPECT_EQ(a.wire_hand, b.wire_hand);
  ASSERT_EQ(a.crossings.size(), b.crossings.size());
  EXPECT_EQ(a.crossings[7].element_b, b.crossings[7].element_b);
  EXPECT_EQ(a.crossings[7].a_over, b.crossings[7].a_over);
  EXPECT_EQ(r.pattern, "1-over-1");
  EXPECT_EQ(r.youngs_modulus, 225e9);
  EXPECT_EQ(r.n_wires, 8);
  std::remove("test_stent_rt.h5");
}

TEST(StentFile, WrongKindAndBadIndicesRefused) {
  {
    H5Writer w("test_stent_kind.h5", "artery");
    w.finish();
  }
  EXPECT_THROW(read_stent("test_stent_kind.h5"), InputError);
  std::remove("test_stent_kind.h5");
  StentData s = small_stent();
  s.geometry.element_nodes[2][1] = 100000;
  write_stent("test_stent_bad.h5", s);
  try {
    read_stent("test_stent_bad.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/elements/nodes[2]"), std::string::npos) << e.what();
  }
  std::remove("test_stent_bad.h5");
  EXPECT_THROW(read_stent("does_not_exist.h5"), InputError);
}
