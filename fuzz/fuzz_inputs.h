// What the fuzz targets and the regression test (tests/io/test_fuzz_regressions.cpp) feed
// to the readers: each function reads one input and returns normally or throws
// InputError; anything else (a crash, a sanitizer report, another exception) is a bug.
#pragma once

#include <string>

namespace braid_fuzz {

/// Parse YAML text as a Config, walk every node (get<double>, get<std::string>, child,
/// items) and check_unused().
void config_text(const std::string& text);
/// Read a mesh file (its extension picks STL or OBJ), then the closedness check.
void mesh_file(const std::string& path);
/// Open an HDF5 file with every reader: read_stent, read_artery, read_sdf, SimReader (+
/// every frame), each expected to succeed or throw InputError.
void hdf5_file(const std::string& path);
/// Write bytes to a process-unique temporary file with the given extension; returns its path.
std::string temp_file(const unsigned char* data, size_t size, const std::string& ext);

}  // namespace braid_fuzz
