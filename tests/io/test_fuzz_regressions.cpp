// Every input kept by fuzzing (fuzz/regressions/: the crashes found, fixed; fuzz/corpus/:
// the seeds) fed to the readers exactly as the fuzz targets do: each must read, or fail
// with an InputError (issue 10).  File names pick the reader: config-*, mesh-*, hdf5-*
// in regressions/, the folder name in corpus/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_inputs.h"

// Under AddressSanitizer (make test-asan) an absurd malloc must return NULL as glibc's
// does: libhdf5 reports that as a read error (fuzz/regressions/hdf5-libhdf5-huge-metadata),
// while ASan's default would abort.  No effect in a build without ASan.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
// libhdf5 itself leaks a few small blocks on the error path of corrupt files (224 bytes
// for the kept inputs, allocated inside libhdf5_serial.so): not ours to fix, so
// LeakSanitizer ignores leaks whose allocation stack is in libhdf5.  Leaks anywhere else
// in this test binary are still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libhdf5\n"; }

namespace {

namespace fs = std::filesystem;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void feed(const std::string& kind, const fs::path& p) {
  const std::string b = bytes(p);
  const auto* d = reinterpret_cast<const unsigned char*>(b.data());
  if (kind == "config") {
    braid_fuzz::config_text(b);
  } else if (kind == "mesh") {
    if (b.empty()) return;
    const std::string t = braid_fuzz::temp_file(d + 1, b.size() - 1, d[0] % 2 ? "obj" : "stl");
    braid_fuzz::mesh_file(t);
    fs::remove(t);
  } else if (kind == "hdf5") {
    const std::string t = braid_fuzz::temp_file(d, b.size(), "h5");
    braid_fuzz::hdf5_file(t);
    fs::remove(t);
  }
}

}  // namespace

TEST(FuzzRegressions, EveryKeptInputReadsOrIsAnInputError) {
  const fs::path root = fs::path(BRAID_SOURCE_DIR) / "fuzz";
  int n = 0;
  for (const char* kind : {"config", "mesh", "hdf5"}) {
    const fs::path c = root / "corpus" / kind;
    if (fs::exists(c))
      for (const auto& e : fs::directory_iterator(c)) {
        EXPECT_NO_THROW(feed(kind, e.path())) << e.path();
        ++n;
      }
  }
  for (const auto& e : fs::directory_iterator(root / "regressions")) {
    const std::string name = e.path().filename().string();
    const std::string kind = name.substr(0, name.find('-'));
    if (kind == "README.md") continue;
    EXPECT_NO_THROW(feed(kind, e.path())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}
