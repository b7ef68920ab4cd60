// End contacts (core/end_contacts.h) on a three-wire braid whose counts follow from its
// construction; the same braid as analysis/tests/test_contact_check.py, so that the C++
// and Python counts are checked against the same numbers.
#include <gtest/gtest.h>

#include "core/end_contacts.h"
#include "core/errors.h"

using namespace braid;

namespace {

constexpr Real kD = 0.04e-3;     // wire diameter [m]
constexpr Real kL = 1e-3;        // wire length [m]
constexpr int kN = 10;           // elements per wire
constexpr Real kH = kL / kN;     // element length [m]

/// Three wires along z in [0, kL].  Wire 1 (wire 0's hand) lies 0.9 D beside wire 0 up
/// to z = 0.3 kL and 3 D away after z = 0.4 kL; wire 2 (the other hand) lies 0.9 D on
/// wire 0's other side from z = 0.7 kL on, 1.2 D before (close, not in contact).  Wire 1
/// is numbered from its high-z end.
struct Bunched {
  std::vector<Vec3> x;
  std::vector<std::array<int64_t, 2>> elements;
  std::vector<int64_t> wire;
  std::vector<Real> rest;
  std::vector<Real> z;
  std::vector<int> hand;
  Bunched() {
    const int hands[3] = {1, 1, -1};
    for (int w = 0; w < 3; ++w) {
      for (int i = 0; i <= kN; ++i) {
        const Real zi = (w == 1 ? kN - i : i) * kH;
        Real xi = 0;
        if (w == 1) xi = zi <= 0.3 * kL + 1e-12 ? 0.9 * kD : 3 * kD;
        if (w == 2) xi = zi >= 0.7 * kL - 1e-12 ? -0.9 * kD : -1.2 * kD;
        x.emplace_back(xi, 0, zi);
        z.push_back(zi);
      }
      for (int i = 0; i < kN; ++i) {
        const int64_t n0 = w * (kN + 1) + i;
        elements.push_back({n0, n0 + 1});
        wire.push_back(w);
        rest.push_back(kH);
        hand.push_back(hands[w]);
      }
    }
  }
  EndContactSet set(Real end_length) const {
    return end_contact_set(elements, wire, rest, z, hand, kD, end_length);
  }
};

}  // namespace

TEST(EndContacts, EndElementsFollowEachWiresOrientation) {
  const Bunched b;
  // two elements at each end of every wire; wire 1 runs from high z to low z
  const EndContactSet s = b.set(2 * kH);
  EXPECT_EQ(s.proximal, (std::vector<int64_t>{0, 1, 18, 19, 20, 21}));
  EXPECT_EQ(s.distal, (std::vector<int64_t>{8, 9, 10, 11, 28, 29}));
  const EndContactSet e = b.set(0.5 * kH);  // the end elements only
  EXPECT_EQ(e.proximal, (std::vector<int64_t>{0, 19, 20}));
  EXPECT_EQ(e.distal, (std::vector<int64_t>{9, 10, 29}));
}

TEST(EndContacts, CountsPairsByEndAndHand) {
  const Bunched b;
  // 0.2 mm = two elements at each end.  Proximal: wire 0's first two elements touch wire
  // 1's last two (2 x 2 pairs, same hand; wire 2 is 1.2 D away there).  Distal: wire 0 and
  // wire 2 (other hand), 2 x 2.  Neighbouring elements of one wire (distance 0) are not pairs.
  EndContacts c = count_end_contacts(b.x, b.set(2 * kH));
  EXPECT_EQ(c.proximal, 4);
  EXPECT_EQ(c.proximal_same_hand, 4);
  EXPECT_EQ(c.distal, 4);
  EXPECT_EQ(c.distal_same_hand, 0);
  c = count_end_contacts(b.x, b.set(0.5 * kH));
  EXPECT_EQ(c.proximal, 1);
  EXPECT_EQ(c.distal, 1);
  // Half a millimetre: wire 1's three elements at 0.9 D (z < 0.3 mm) touch the wire-0
  // elements they overlap or meet end to end (2 + 3 + 3 pairs); its slanted element
  // (0.9 D at z = 0.3 mm, 3 D at 0.4 mm) touches the two wire-0 elements meeting at
  // z = 0.3 mm; the nearest other pair is 2.3 D apart.  All of one hand.
  c = count_end_contacts(b.x, b.set(5 * kH));
  EXPECT_EQ(c.proximal, 10);
  EXPECT_EQ(c.proximal_same_hand, 10);
  // Spread the braid radially by 1.2: wire 1 and wire 2 now sit at 1.08 D, out of contact.
  std::vector<Vec3> wide = b.x;
  for (auto& p : wide) p.x() *= 1.2;
  c = count_end_contacts(wide, b.set(2 * kH));
  EXPECT_EQ(c.proximal, 0);
  EXPECT_EQ(c.distal, 0);
}

TEST(EndContacts, BadInputIsAnInputError) {
  const Bunched b;
  EXPECT_THROW(b.set(0.0), InputError);
  EXPECT_THROW(end_contact_set(b.elements, b.wire, b.rest, b.z, b.hand, 0.0, kH), InputError);
  std::vector<int> short_hand(b.hand.begin(), b.hand.end() - 1);
  EXPECT_THROW(end_contact_set(b.elements, b.wire, b.rest, b.z, short_hand, kD, kH), InputError);
  std::vector<Real> short_z(b.z.begin(), b.z.end() - 1);
  EXPECT_THROW(end_contact_set(b.elements, b.wire, b.rest, short_z, b.hand, kD, kH), InputError);
  const std::vector<Vec3> few(b.x.begin(), b.x.begin() + 5);
  EXPECT_THROW(count_end_contacts(few, b.set(kH)), InputError);
}
