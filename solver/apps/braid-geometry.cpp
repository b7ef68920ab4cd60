// braid-geometry: not implemented yet (see the issue tracker).
//
//   braid-geometry --help
#include "io/cli.h"

int main(int argc, char** argv) {
  braid::Cli cli("braid-geometry", "braidsim geometry stage (not implemented yet)", "  braid-geometry --help\n");
  cli.add_io("input files", "output file", true);
  return cli.run(argc, argv, [] () -> int {
    throw braid::RuntimeError("not implemented yet");
  });
}
