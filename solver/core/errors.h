// Error kinds shared by all stages, mapped to the documented exit codes:
//   0 success, 1 runtime or I/O error, 2 usage or input error, 3 numerical instability.
#pragma once

#include <stdexcept>
#include <string>

namespace braid {

enum ExitCode : int { kExitOk = 0, kExitRuntime = 1, kExitInput = 2, kExitInstability = 3 };

/// Bad input: a config key, a file of the wrong kind, an out-of-range value (exit 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// I/O or other runtime failure (exit 1).
struct RuntimeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The simulation became unstable: NaN/Inf, energy blow-up, step collapse (exit 3).
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace braid
