// libFuzzer target: the strict YAML config reader (io/config.h).  `make fuzz`.
#include "fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, size_t size) {
  braid_fuzz::config_text(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
