// libFuzzer target: the STL/OBJ mesh reader (io/mesh_file.h) and the mesh checks.  The
// first byte picks the format (even: .stl, odd: .obj); the rest is the file.  `make fuzz`.
#include <cstdio>

#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  if (size < 1) return 0;
  const std::string p = braid_fuzz::temp_file(data + 1, size - 1, data[0] % 2 ? "obj" : "stl");
  braid_fuzz::mesh_file(p);
  std::remove(p.c_str());
  return 0;
}
