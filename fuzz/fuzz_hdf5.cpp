// libFuzzer target: the HDF5 readers (stent, artery, SDF, simulation), fed the input as a
// file.  `make fuzz`.
#include <cstdio>

#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  const std::string p = braid_fuzz::temp_file(data, size, "h5");
  braid_fuzz::hdf5_file(p);
  std::remove(p.c_str());
  return 0;
}
