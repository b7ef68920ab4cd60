// braid-post: not implemented yet (see the issue tracker).
//
//   braid-post --help
#include "io/cli.h"

int main(int argc, char** argv) {
  braid::Cli cli("braid-post", "braidsim post stage (not implemented yet)", "  braid-post --help\n");
  cli.add_io("input files", "output file", true);
  return cli.run(argc, argv, [] () -> int {
    throw braid::RuntimeError("not implemented yet");
  });
}
