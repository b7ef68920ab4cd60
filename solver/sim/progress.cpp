#include "sim/progress.h"

#include <unistd.h>

#include <cstdio>

namespace braid {

Progress::Progress(double interval_s, bool quiet)
    : start_(std::chrono::steady_clock::now()), last_(start_), interval_(interval_s),
      quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool Progress::due() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_) return false;
  last_ = now;
  return true;
}

double progress_eta(double elapsed, double fraction, double start_fraction) {
  const double done = fraction - start_fraction;
  return done > 1e-6 ? elapsed * (1 - fraction) / done : -1;
}

void Progress::update(double fraction, const std::string& status) {
  if (start_fraction_ < 0) start_fraction_ = fraction;
  if (quiet_ || !due()) return;
  const double t = elapsed();
  const double eta = progress_eta(t, fraction, start_fraction_);
  char buf[96];
  if (eta >= 0)
    std::snprintf(buf, sizeof buf, "[%5.1f%%] wall %.0f s, ETA %.0f s | ", 100 * fraction, t, eta);
  else
    std::snprintf(buf, sizeof buf, "[%5.1f%%] wall %.0f s | ", 100 * fraction, t);
  std::fprintf(stderr, tty_ ? "\r%s%s\033[K" : "%s%s\n", buf, status.c_str());
  std::fflush(stderr);
}

void Progress::done(const std::string& status) {
  if (quiet_) return;
  std::fprintf(stderr, tty_ ? "\r[100.0%%] wall %.1f s | %s\033[K\n" : "[100.0%%] wall %.1f s | %s\n",
               elapsed(), status.c_str());
}

}  // namespace braid
