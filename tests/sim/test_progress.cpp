// The progress line's ETA counts only the progress this process made: a run restarted
// at 40 % (or started from a shared crimp) that took 60 s to reach 70 % has 60 s x 30/30
// left, not 60 s x 30/70.
#include <gtest/gtest.h>

#include "sim/progress.h"

TEST(Progress, EtaCountsOnlyThisProcessesProgress) {
  EXPECT_DOUBLE_EQ(braid::progress_eta(60, 0.7, 0.4), 60.0);
  EXPECT_DOUBLE_EQ(braid::progress_eta(30, 0.25, 0.0), 90.0);  // a fresh run: as before
  EXPECT_EQ(braid::progress_eta(5, 0.4, 0.4), -1);             // no progress yet: unknown
  EXPECT_DOUBLE_EQ(braid::progress_eta(10, 1.0, 0.5), 0.0);
}
