// The reduced-size stress suite (issue 10): scripts/stress.sh on the tiny 6-wire stent
// for the cases of configs/stress/ that take a second or two each (near_parallel,
// grid_aligned and long_run are left to make stress); each must finish with exit 0 and
// finite, bounded energy (the solver's bound) or exit 3 with a diagnosis.  The
// full-size suite is `make stress` (docs/robustness.md has its numbers).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cli_util.h"

class Stress : public braid_test::ScratchTest {};

TEST_F(Stress, TinyCasesCompleteOrStopWithDiagnosis) {
  const std::string src = BRAID_SOURCE_DIR;
  const auto r = run(src + "/scripts/stress.sh " BRAID_BIN_DIR " " + dir.string() +
                     " tiny curvature_015 crimp_05 stiff_contact aggressive_tolerance");
  std::ifstream in(at("summary.tsv"));
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(r.code, 0) << r.err << "\n" << ss.str();
  EXPECT_EQ(ss.str().find("NON-FINITE"), std::string::npos) << ss.str();
}
