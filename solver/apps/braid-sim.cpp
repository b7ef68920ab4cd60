// braid-sim: not implemented yet (see the issue tracker).
//
//   braid-sim --help
#include "io/cli.h"

int main(int argc, char** argv) {
  braid::Cli cli("braid-sim", "braidsim sim stage (not implemented yet)", "  braid-sim --help\n");
  cli.add_io("input files", "output file", true);
  return cli.run(argc, argv, [] () -> int {
    throw braid::RuntimeError("not implemented yet");
  });
}
