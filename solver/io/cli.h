// The command-line convention shared by the four executables (SPEC.md):
//   braid-X [options] INPUT... -o OUTPUT
// with -h/--help (sample command lines included), --version, --threads N, and exit codes
//   0 success, 1 runtime/I/O error, 2 usage or input error, 3 numerical instability.
//
//   int main(int argc, char** argv) {
//     braid::Cli cli("braid-sdf", "Fill a signed distance grid", kExamples);
//     cli.app.add_option("--cell-mm", cell, "...");
//     return cli.run(argc, argv, [&] { ...; return 0; });
//   }
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/errors.h"

namespace braid {

class Cli {
 public:
  /// `examples`: sample command lines shown at the end of --help.
  Cli(std::string name, const std::string& description, const std::string& examples);

  /// Adds the positional INPUT... (required unless `optional`) and -o/--output.
  void add_io(const std::string& input_help, const std::string& output_help, bool optional = false);
  /// Adds --threads N (0 = all cores); sets the OpenMP thread count before the body runs.
  void add_threads();

  /// Parse, run `body`, map exceptions to exit codes with a one-line "name: error: ..." message.
  int run(int argc, char** argv, const std::function<int()>& body);

  CLI::App app;
  std::vector<std::string> inputs;
  std::string output;
  int threads = 0;
  bool quiet = false;

 private:
  std::string name_;
  bool has_threads_ = false;
};

}  // namespace braid
