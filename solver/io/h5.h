// Small HDF5 layer (C API) for braidsim's files.
//
// Every braidsim file carries two root attributes: `braidsim_kind` ("stent", "artery",
// "sdf", "simulation", "post", "checkpoint") and `braidsim_format` (an integer version).
// H5Reader::expect_kind() refuses files of the wrong kind with an InputError.
//
// H5Writer writes to "<path>.part" and renames onto <path> only in finish(); a writer
// destroyed before finish() (an exception, a kill) leaves no file that looks complete.
// Object time stamps are off so reruns are byte-identical (ECOSYSTEM.md).
//
// Arrays are row-major; `shape` lists the extents ({N, 3} for N points).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/errors.h"

namespace braid {

constexpr int kFormatVersion = 1;

class H5Writer {
 public:
  /// Create `<path>.part` (truncating it); the file's kind is written as an attribute.
  H5Writer(const std::string& path, const std::string& kind);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  /// Datasets; intermediate groups are created.  `shape` product must match data size.
  void write(const std::string& name, const std::vector<double>& data,
             const std::vector<size_t>& shape);
  void write(const std::string& name, const std::vector<int64_t>& data,
             const std::vector<size_t>& shape);
  void write(const std::string& name, const std::vector<double>& data) {
    write(name, data, {data.size()});
  }
  void write(const std::string& name, const std::vector<int64_t>& data) {
    write(name, data, {data.size()});
  }
  /// A 1-D dataset of strings.
  void write_strings(const std::string& name, const std::vector<std::string>& data);

  /// Attributes on an object ("/" for the root); the object (a group) is created if needed.
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, int64_t value);
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, const std::vector<double>& value);
  void attr(const std::string& object, const std::string& name, const char* value) {
    attr(object, name, std::string(value));
  }

  void group(const std::string& name);
  /// Flush to disk (completed frames survive a crash).
  void flush();
  /// Close and atomically rename onto the final path.
  void finish();
  const std::string& path() const { return path_; }

 private:
  long long open_object(const std::string& object);
  std::string path_, part_;
  long long file_ = -1;
  long long lcpl_ = -1, dcpl_ = -1;
};

class H5Reader {
 public:
  /// Open read-only; a missing, truncated or non-HDF5 file is an InputError naming it.
  explicit H5Reader(const std::string& path);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  /// InputError unless the root attribute braidsim_kind equals `kind`.
  void expect_kind(const std::string& kind) const;
  std::string kind() const;

  bool has(const std::string& name) const;
  /// Read a dataset; `shape` (optional) receives its extents.  Missing -> InputError.
  std::vector<double> doubles(const std::string& name, std::vector<size_t>* shape = nullptr) const;
  std::vector<int64_t> ints(const std::string& name, std::vector<size_t>* shape = nullptr) const;
  std::vector<std::string> strings(const std::string& name) const;
  /// Read with a required shape (-1 = any extent in that dimension).
  std::vector<double> doubles(const std::string& name, const std::vector<long>& expect) const;
  std::vector<int64_t> ints(const std::string& name, const std::vector<long>& expect) const;

  bool has_attr(const std::string& object, const std::string& name) const;
  double attr_double(const std::string& object, const std::string& name) const;
  int64_t attr_int(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& object, const std::string& name) const;
  /// Names of the members of a group, sorted.
  std::vector<std::string> members(const std::string& group) const;

  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::string path_;
  long long file_ = -1;
};

/// SHA-256 of a file's bytes, hex (provenance of inputs).
std::string file_sha256(const std::string& path);
/// SHA-256 of a byte string, hex.
std::string sha256(const std::string& bytes);

}  // namespace braid
