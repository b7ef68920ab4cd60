// braid-sdf: not implemented yet (see the issue tracker).
//
//   braid-sdf --help
#include "io/cli.h"

int main(int argc, char** argv) {
  braid::Cli cli("braid-sdf", "braidsim sdf stage (not implemented yet)", "  braid-sdf --help\n");
  cli.add_io("input files", "output file", true);
  return cli.run(argc, argv, [] () -> int {
    throw braid::RuntimeError("not implemented yet");
  });
}
