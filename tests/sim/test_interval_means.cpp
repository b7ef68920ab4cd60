// IntervalMeans: the mean of a per-step quantity over the interval since the last sample
// is its time integral over the interval length, for steps of unequal length; restart()
// starts the next interval; save()/load() carry an open interval across a restart.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "sim/interval_means.h"

using braid::IntervalMeans;

TEST(IntervalMeans, MeanIsTheIntegralOverTheInterval) {
  IntervalMeans<2> m(1.0);
  EXPECT_FALSE(m.elapsed(1.0));  // no time yet: no mean
  // f0 = 2 for 0.1 s, then 5 for 0.3 s; f1 = -1 throughout
  m.add(0, 0.1, 2.0);
  m.add(1, 0.1, -1.0);
  m.add(0, 0.3, 5.0);
  m.add(1, 0.3, -1.0);
  ASSERT_TRUE(m.elapsed(1.4));
  EXPECT_DOUBLE_EQ(m.mean(0, 1.4), (0.1 * 2 + 0.3 * 5) / 0.4);
  EXPECT_DOUBLE_EQ(m.mean(1, 1.4), -1.0);
  m.restart(1.4);
  EXPECT_FALSE(m.elapsed(1.4));
  m.add(0, 0.2, 3.0);
  EXPECT_NEAR(m.mean(0, 1.6), 3.0, 1e-12);  // the first interval's integral is gone (1.6 - 1.4 != 0.2 exactly)
  EXPECT_DOUBLE_EQ(m.mean(1, 1.6), 0.0);
}

TEST(IntervalMeans, SaveAndLoadContinueTheOpenInterval) {
  IntervalMeans<2> a(0.5);
  a.add(0, 0.25, 4.0);
  a.add(1, 0.25, 8.0);
  const std::vector<double> saved = a.save();
  ASSERT_EQ(saved.size(), 3u);
  EXPECT_EQ(saved[2], 0.5);
  IntervalMeans<2> b;
  b.load(saved, "ckpt.h5: /tally");
  a.add(0, 0.25, 0.0);
  b.add(0, 0.25, 0.0);
  EXPECT_EQ(a.mean(0, 1.0), b.mean(0, 1.0));
  EXPECT_EQ(a.mean(1, 1.0), b.mean(1, 1.0));
  EXPECT_DOUBLE_EQ(b.mean(0, 1.0), 2.0);
  try {
    b.load({1.0, 2.0}, "ckpt.h5: /tally");
    FAIL() << "a wrong size was accepted";
  } catch (const braid::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ckpt.h5: /tally: expected 3 values"), std::string::npos) << e.what();
  }
}
