// BroadPhase: finds exactly the pairs brute force finds (randomised wires, several skins
// and exclusion widths), never lists excluded neighbours, rebuilds only after a node has
// moved more than half the skin, and the list stays a superset of contacts until then.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/broad_phase.h"
#include "core/errors.h"
#include "core/segment_distance.h"
#include "test_contact_util.h"

using namespace braid;
using braid::testing::Scene;

namespace {

// Random-walk wires in a box of side L: dense enough that many pairs are candidates.
Scene random_wires(unsigned seed, int wires, int elems, Real L) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1), d(-1, 1);
  Scene sc;
  for (int w = 0; w < wires; ++w) {
    std::vector<Vec3> pts{Vec3(u(rng), u(rng), u(rng)) * L};
    Vec3 dir = Vec3(d(rng), d(rng), d(rng)).normalized();
    for (int i = 0; i < elems; ++i) {
      dir = (dir + 2.0 * Vec3(d(rng), d(rng), d(rng))).normalized();
      pts.push_back(pts.back() + 1.5e-4 * dir);
    }
    braid::testing::add_wire(sc, pts);
  }
  return sc;
}

// Unit directions for moving every node of `sc` along its own straight line.
std::vector<Vec3> random_directions(const Scene& sc, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> d(-1, 1);
  std::vector<Vec3> dir(sc.state.x.size());
  for (auto& v : dir) v = Vec3(d(rng), d(rng), d(rng)).normalized();
  return dir;
}

// Every non-excluded pair within contact distance at x (brute force) is in bp.pairs().
::testing::AssertionResult lists_every_contact(const BroadPhase& bp, const Scene& sc, const std::vector<Vec3>& x) {
  for (int a = 0; a < sc.model.num_elements(); ++a)
    for (int b = a + 1; b < sc.model.num_elements(); ++b) {
      if (bp.excluded(a, b)) continue;
      const auto& ea = sc.model.elements[a].nodes;
      const auto& eb = sc.model.elements[b].nodes;
      const Real dist = segment_closest(x[ea[0]], x[ea[1]], x[eb[0]], x[eb[1]]).distance;
      if (dist <= bp.element_radius(a) + bp.element_radius(b) &&
          !std::binary_search(bp.pairs().begin(), bp.pairs().end(), ElementPair(a, b)))
        return ::testing::AssertionFailure() << "pair (" << a << ", " << b << ") in contact but not listed";
    }
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(BroadPhase, MatchesBruteForceRandomised) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    Scene sc = random_wires(seed, 12, 40, 0.4e-3);
    for (Real skin : {1e-5, 4e-5, 2e-4}) {
      for (int excl : {1, 3}) {
        BroadPhaseParams p{skin, excl};
        BroadPhase bp(sc.model, p);
        bp.build(sc.state.x);
        const auto ref = brute_force_pairs(sc.model, sc.state.x, p);
        ASSERT_GT(ref.size(), 10u) << "test scene too sparse";
        EXPECT_EQ(bp.pairs(), ref) << "seed " << seed << " skin " << skin << " excl " << excl;
      }
    }
  }
}

TEST(BroadPhase, ExcludesNeighboursOfTheSameWire) {
  Scene sc;
  std::vector<Vec3> pts;
  // A tight zig-zag so that neighbours are close.
  for (int i = 0; i < 30; ++i) pts.push_back(Vec3(i * 2e-5, (i % 2) * 1.4e-4, 0));
  braid::testing::add_wire(sc, pts);
  for (int excl : {1, 2, 4}) {
    BroadPhase bp(sc.model, BroadPhaseParams{5e-5, excl});
    bp.build(sc.state.x);
    ASSERT_FALSE(bp.pairs().empty());
    for (const auto& [a, b] : bp.pairs()) EXPECT_GT(b - a, excl);
  }
}

TEST(BroadPhase, RebuildsOnlyAfterHalfSkinAndStaysSuperset) {
  Scene sc = random_wires(7, 8, 30, 0.4e-3);
  const Real skin = 4e-5;
  BroadPhaseParams p{skin, 1};
  BroadPhase bp(sc.model, p);
  EXPECT_TRUE(bp.update(sc.state.x));  // first call builds
  std::vector<Vec3> x = sc.state.x;
  const std::vector<Vec3> dir = random_directions(sc, 3);
  const Real step = 0.03 * skin;
  int rebuilds = 0;
  for (int k = 1; k <= 100; ++k) {
    for (size_t i = 0; i < x.size(); ++i) x[i] = sc.state.x[i] + k * step * dir[i];
    const bool rebuilt = bp.update(x);
    rebuilds += rebuilt;
    ASSERT_TRUE(lists_every_contact(bp, sc, x)) << k;
  }
  // Every node moves 0.03 skin per call: a rebuild every 17 calls (0.51 > 0.5 skin).
  EXPECT_EQ(rebuilds, 100 / 17);
  EXPECT_EQ(bp.builds(), 1 + 100 / 17);
}

// The second-level list: right after a build it is exactly the brute-force list with the
// inner skin; under motion it is refiltered after inner_skin/2 and stays a superset of the
// pairs in contact, while the cell list is rebuilt only after skin/2.
TEST(BroadPhase, InnerListIsFilteredAndStaysSuperset) {
  Scene sc = random_wires(11, 8, 30, 0.4e-3);
  const Real skin = 4e-5, inner = 1e-5;
  BroadPhaseParams p{skin, 1, inner};
  BroadPhase bp(sc.model, p);
  EXPECT_TRUE(bp.update(sc.state.x));
  EXPECT_EQ(bp.pairs(), brute_force_pairs(sc.model, sc.state.x, BroadPhaseParams{inner, 1}));
  EXPECT_EQ(bp.outer_pairs(), brute_force_pairs(sc.model, sc.state.x, BroadPhaseParams{skin, 1}));
  ASSERT_LT(bp.pairs().size(), bp.outer_pairs().size());
  std::vector<Vec3> x = sc.state.x;
  const std::vector<Vec3> dir = random_directions(sc, 4);
  const Real step = 0.03 * inner;
  int changes = 0;
  for (int k = 1; k <= 100; ++k) {
    for (size_t i = 0; i < x.size(); ++i) x[i] = sc.state.x[i] + k * step * dir[i];
    changes += bp.update(x);
    ASSERT_TRUE(lists_every_contact(bp, sc, x)) << k;
  }
  // Every node moves 0.03 inner = 0.0075 skin per call: the cell list is rebuilt after
  // 67 calls (0.5025 skin), the inner list refiltered every 17 calls (0.51 inner).
  // Filters: at the builds (k = 0, 67) and at k = 17, 34, 51, 84.
  EXPECT_EQ(bp.builds(), 2);
  EXPECT_EQ(bp.filters(), 6);
  EXPECT_EQ(changes, 5);  // every change of pairs() inside the loop is reported
}

TEST(BroadPhase, RejectsAnInnerSkinNotBelowTheSkin) {
  Scene sc = random_wires(1, 2, 5, 0.4e-3);
  EXPECT_THROW(BroadPhase(sc.model, BroadPhaseParams{1e-5, 1, 1e-5}), InputError);
  EXPECT_THROW(BroadPhase(sc.model, BroadPhaseParams{1e-5, 1, -1e-6}), InputError);
}

// certainly_apart's bound is 2 m (m the largest move of the four nodes since the filter),
// and it is tight: two crossing rods with gap g between their surfaces, each moved by m
// straight towards the other, touch exactly when 2 m >= g.  So the pair must not be
// reported apart at 2 m = 1.001 g (it is in contact), and is at 2 m = 0.999 g.
TEST(BroadPhase, CertainlyApartIsTheTightBoundOfTwoMovingRods) {
  const Real r = 0.02e-3, g = 4e-6;
  Scene sc;
  braid::testing::add_straight(sc, Vec3(-3e-4, 0, 2 * r + g), Vec3(3e-4, 0, 2 * r + g), 4);
  braid::testing::add_straight(sc, Vec3(0, -3e-4, 0), Vec3(0, 3e-4, 0), 4);
  for (const Real ratio : {0.999, 1.001}) {
    BroadPhase bp(sc.model, BroadPhaseParams{4e-5, 1, 1e-5});
    bp.update(sc.state.x);
    const auto it = std::find(bp.pairs().begin(), bp.pairs().end(), ElementPair(1, 5));  // the crossing elements
    ASSERT_NE(it, bp.pairs().end());
    const int k = static_cast<int>(it - bp.pairs().begin());
    auto apart = [&] {
      const auto& ea = sc.model.elements[1].nodes;
      const auto& eb = sc.model.elements[5].nodes;
      return bp.certainly_apart(k, ea[0], ea[1], eb[0], eb[1]);
    };
    EXPECT_TRUE(apart());
    std::vector<Vec3> x = sc.state.x;
    const Real m = 0.5 * ratio * g;  // < inner skin / 2: no refilter
    for (int i = 0; i < 5; ++i) x[i].z() -= m;
    for (int i = 5; i < 10; ++i) x[i].z() += m;
    EXPECT_FALSE(bp.update(x));
    ASSERT_EQ(bp.pairs()[k], ElementPair(1, 5));
    const Real dist = segment_closest(x[1], x[2], x[6], x[7]).distance;
    EXPECT_EQ(apart(), ratio < 1) << ratio;
    EXPECT_EQ(dist > 2 * r, ratio < 1) << ratio;  // the bound is the contact
  }
}

// Under random motion (every node along its own line; four refilters, or rebuilds without
// the inner list),
// no pair reported apart is within contact distance, and the bound spares most pairs.
TEST(BroadPhase, CertainlyApartPairsAreNeverInContact) {
  Scene sc = random_wires(13, 10, 30, 0.3e-3);
  const Real skin = 4e-5, inner = 1e-5;
  for (const Real inner_skin : {inner, Real(0)}) {
    BroadPhase bp(sc.model, BroadPhaseParams{skin, 1, inner_skin});
    std::vector<Vec3> x = sc.state.x;
    const std::vector<Vec3> dir = random_directions(sc, 5);
    long apart = 0, listed = 0, touching = 0;
    const Real move = 0.02 * (inner_skin > 0 ? inner_skin : skin);  // per step: a filter every 25 steps
    for (int step = 0; step <= 100; ++step) {
      for (size_t i = 0; i < x.size(); ++i) x[i] = sc.state.x[i] + step * move * dir[i];
      bp.update(x);
      for (size_t k = 0; k < bp.pairs().size(); ++k) {
        const auto [a, b] = bp.pairs()[k];
        const auto& ea = sc.model.elements[a].nodes;
        const auto& eb = sc.model.elements[b].nodes;
        const Real reach = bp.element_radius(a) + bp.element_radius(b);
        const Real dist = segment_closest(x[ea[0]], x[ea[1]], x[eb[0]], x[eb[1]]).distance;
        const bool is_apart = bp.certainly_apart(static_cast<int>(k), ea[0], ea[1], eb[0], eb[1]);
        ASSERT_FALSE(is_apart && dist < reach) << "pair " << a << ", " << b << " at step " << step;
        apart += is_apart;
        touching += dist < reach;
        ++listed;
      }
    }
    EXPECT_EQ(inner_skin > 0 ? bp.filters() : bp.builds(), 5);
    EXPECT_GT(touching, 100);          // contacts were there to be missed
    EXPECT_GT(apart, listed / 4);      // and the bound spared many of the others
    EXPECT_LT(apart, listed - touching);
  }
}
