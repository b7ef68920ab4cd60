#include "fuzz_inputs.h"

#include <unistd.h>

#include <fstream>

#include "core/errors.h"
#include "core/triangle_mesh.h"
#include "io/artery_file.h"
#include "io/config.h"
#include "io/mesh_file.h"
#include "io/sdf_file.h"
#include "io/sim_reader.h"
#include "io/stent_file.h"

namespace braid_fuzz {
namespace {

void walk(const braid::Config& c, int depth) {
  if (depth > 32) return;
  if (c.is_map()) {
    for (const std::string& k : c.keys()) {
      try { (void)c.get<double>(k); } catch (const braid::InputError&) {}
      try { (void)c.get<std::string>(k); } catch (const braid::InputError&) {}
      try { (void)c.get<int>(k); } catch (const braid::InputError&) {}
      try { (void)c.get<bool>(k); } catch (const braid::InputError&) {}
      try { (void)c.numbers(k); } catch (const braid::InputError&) {}
      try { walk(c.child(k), depth + 1); } catch (const braid::InputError&) {}
      try {
        for (const braid::Config& item : c.items(k)) walk(item, depth + 1);
      } catch (const braid::InputError&) {}
    }
  }
}

template <class F>
void input_error_ok(F f) {
  try {
    f();
  } catch (const braid::InputError&) {
  }
}

}  // namespace

void config_text(const std::string& text) {
  input_error_ok([&] {
    const braid::Config c = braid::Config::parse(text, "fuzz.yaml");
    walk(c, 0);
    c.check_unused();
  });
}

void mesh_file(const std::string& path) {
  input_error_ok([&] {
    const braid::TriangleMesh m = braid::read_mesh(path);
    braid::check_closed_manifold(m, path);
    braid::check_no_self_intersection(m, path);
  });
}

void hdf5_file(const std::string& path) {
  input_error_ok([&] { (void)braid::read_stent(path); });
  input_error_ok([&] { (void)braid::read_artery(path); });
  input_error_ok([&] { (void)braid::read_sdf(path); });
  input_error_ok([&] {
    braid::SimReader r(path);
    for (size_t i = 0; i < r.frames().size(); ++i) (void)r.read_frame(i);
  });
}

std::string temp_file(const unsigned char* data, size_t size, const std::string& ext) {
  const std::string p = "/tmp/braid_fuzz_" + std::to_string(getpid()) + "." + ext;
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

}  // namespace braid_fuzz
