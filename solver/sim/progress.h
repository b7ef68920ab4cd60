// Progress reporting for long runs: at most one line per `interval` seconds of wall
// clock.  On a terminal the line is redrawn in place; otherwise (Snakemake logs) plain
// lines are written, never '\r' (ECOSYSTEM.md).
#pragma once

#include <chrono>
#include <string>

namespace braid {

/// Remaining wall time [s] after `elapsed` s in which the job went from `start_fraction`
/// (where this process began: 0, or a restart's or a shared crimp's fraction) to
/// `fraction`; -1 while too little progress was made to tell.
double progress_eta(double elapsed, double fraction, double start_fraction);

class Progress {
 public:
  explicit Progress(double interval_s = 2.0, bool quiet = false);
  /// Report `fraction` in [0,1] of the whole job done, with a free-form status text; an
  /// ETA is derived from the elapsed wall time and the progress since the first call (a
  /// restarted run does not count the part done before it).  Cheap when called more often
  /// than the interval.
  void update(double fraction, const std::string& status);
  /// Final line.
  void done(const std::string& status);
  double elapsed() const;

 private:
  bool due();
  std::chrono::steady_clock::time_point start_, last_;
  double interval_;
  bool quiet_, tty_;
  double start_fraction_ = -1;  ///< fraction of the first update (-1: none yet)
};

}  // namespace braid
