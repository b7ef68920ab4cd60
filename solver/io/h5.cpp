#include "io/h5.h"

#include <hdf5.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>

namespace braid {

namespace {

struct Silencer {  // HDF5 prints its error stack by default; we throw our own messages
  Silencer() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Silencer silencer;

size_t product(const std::vector<size_t>& shape) {
  return std::accumulate(shape.begin(), shape.end(), size_t(1), std::multiplies<size_t>());
}

std::string parent_of(const std::string& name) {
  const auto slash = name.find_last_of('/');
  if (slash == std::string::npos || slash == 0) return "/";
  return name.substr(0, slash);
}

}  // namespace

// ---------------------------------------------------------------- writer

H5Writer::H5Writer(const std::string& path, const std::string& kind)
    : path_(path), part_(path + ".part") {
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  file_ = H5Fcreate(part_.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  if (file_ < 0) throw RuntimeError(path + ": cannot create HDF5 file (is the directory writable?)");
  lcpl_ = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl_, 1);
  dcpl_ = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl_, 0);
  attr("/", "braidsim_kind", kind);
  attr("/", "braidsim_format", int64_t(kFormatVersion));
}

H5Writer::~H5Writer() {
  if (file_ >= 0) {
    H5Fclose(file_);
    std::remove(part_.c_str());
  }
  if (lcpl_ >= 0) H5Pclose(lcpl_);
  if (dcpl_ >= 0) H5Pclose(dcpl_);
}

void H5Writer::group(const std::string& name) {
  if (name == "/" || H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0) return;
  hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, 0);
  hid_t g = H5Gcreate2(file_, name.c_str(), lcpl_, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (g < 0) throw RuntimeError(path_ + ": cannot create group " + name);
  H5Gclose(g);
}

long long H5Writer::open_object(const std::string& object) {
  if (object != "/" && H5Lexists(file_, object.c_str(), H5P_DEFAULT) <= 0) group(object);
  hid_t o = H5Oopen(file_, object.c_str(), H5P_DEFAULT);
  if (o < 0) throw RuntimeError(path_ + ": cannot open " + object);
  return o;
}

static void write_dataset(long long file, long long lcpl, long long dcpl, const std::string& path,
                          const std::string& name, hid_t type, const void* data,
                          const std::vector<size_t>& shape) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(file, name.c_str(), type, space, lcpl, dcpl, H5P_DEFAULT);
  if (d < 0) {
    H5Sclose(space);
    throw RuntimeError(path + ": cannot create dataset " + name);
  }
  herr_t st = product(shape) ? H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(d);
  H5Sclose(space);
  if (st < 0) throw RuntimeError(path + ": cannot write dataset " + name + " (disk full?)");
}

void H5Writer::write(const std::string& name, const std::vector<double>& data,
                     const std::vector<size_t>& shape) {
  if (product(shape) != data.size())
    throw RuntimeError("internal: shape of " + name + " does not match its data");
  group(parent_of(name));
  write_dataset(file_, lcpl_, dcpl_, path_, name, H5T_NATIVE_DOUBLE, data.data(), shape);
}

void H5Writer::write(const std::string& name, const std::vector<int64_t>& data,
                     const std::vector<size_t>& shape) {
  if (product(shape) != data.size())
    throw RuntimeError("internal: shape of " + name + " does not match its data");
  group(parent_of(name));
  write_dataset(file_, lcpl_, dcpl_, path_, name, H5T_NATIVE_INT64, data.data(), shape);
}

void H5Writer::write_strings(const std::string& name, const std::vector<std::string>& data) {
  group(parent_of(name));
  std::vector<const char*> ptrs;
  for (const auto& s : data) ptrs.push_back(s.c_str());
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  write_dataset(file_, lcpl_, dcpl_, path_, name, type, ptrs.data(), {data.size()});
  H5Tclose(type);
}

static void write_attr(long long obj, const std::string& path, const std::string& name, hid_t type,
                       hid_t space, const void* data) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t st = a >= 0 ? H5Awrite(a, type, data) : -1;
  if (a >= 0) H5Aclose(a);
  if (st < 0) throw RuntimeError(path + ": cannot write attribute " + name);
}

void H5Writer::attr(const std::string& object, const std::string& name, double value) {
  hid_t o = open_object(object);
  hid_t s = H5Screate(H5S_SCALAR);
  write_attr(o, path_, name, H5T_NATIVE_DOUBLE, s, &value);
  H5Sclose(s);
  H5Oclose(o);
}

void H5Writer::attr(const std::string& object, const std::string& name, int64_t value) {
  hid_t o = open_object(object);
  hid_t s = H5Screate(H5S_SCALAR);
  write_attr(o, path_, name, H5T_NATIVE_INT64, s, &value);
  H5Sclose(s);
  H5Oclose(o);
}

void H5Writer::attr(const std::string& object, const std::string& name, const std::string& value) {
  hid_t o = open_object(object);
  hid_t s = H5Screate(H5S_SCALAR);
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, value.size() ? value.size() : 1);
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  write_attr(o, path_, name, t, s, value.size() ? value.data() : "");
  H5Tclose(t);
  H5Sclose(s);
  H5Oclose(o);
}

void H5Writer::attr(const std::string& object, const std::string& name,
                    const std::vector<double>& value) {
  hid_t o = open_object(object);
  hsize_t n = value.size();
  hid_t s = H5Screate_simple(1, &n, nullptr);
  write_attr(o, path_, name, H5T_NATIVE_DOUBLE, s, value.data());
  H5Sclose(s);
  H5Oclose(o);
}

void H5Writer::flush() {
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0) throw RuntimeError(path_ + ": flush failed (disk full?)");
}

void H5Writer::finish() {
  if (file_ < 0) return;
  herr_t st = H5Fclose(file_);
  file_ = -1;
  if (st < 0) {
    std::remove(part_.c_str());
    throw RuntimeError(path_ + ": closing the file failed (disk full?)");
  }
  if (std::rename(part_.c_str(), path_.c_str()) != 0) {
    std::remove(part_.c_str());
    throw RuntimeError(path_ + ": cannot rename " + part_ + " onto it");
  }
}

// ---------------------------------------------------------------- reader

H5Reader::H5Reader(const std::string& path) : path_(path) {
  std::ifstream probe(path);
  if (!probe) throw InputError(path + ": file not found or not readable");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file (or truncated)");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw InputError(path + ": cannot open HDF5 file (truncated or corrupt?)");
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5Reader::fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

std::string H5Reader::kind() const {
  if (!has_attr("/", "braidsim_kind")) return "";
  return attr_string("/", "braidsim_kind");
}

void H5Reader::expect_kind(const std::string& expected) const {
  const std::string k = kind();
  if (k.empty()) fail("not a braidsim file (no braidsim_kind attribute); expected a " + expected + " file");
  if (k != expected) fail("is a braidsim " + k + " file, expected a " + expected + " file");
}

bool H5Reader::has(const std::string& name) const {
  // Check every prefix so that a missing group does not make H5Lexists fail.
  size_t pos = 0;
  while (true) {
    pos = name.find('/', pos + 1);
    const std::string prefix = name.substr(0, pos);
    if (!prefix.empty() && prefix != "/" && H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (pos == std::string::npos) return true;
  }
}

template <class T>
static std::vector<T> read_dataset(long long file, const std::string& path, const std::string& name,
                                   hid_t type, std::vector<size_t>* shape) {
  hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (d < 0) throw InputError(path + ": dataset " + name + " missing");
  hid_t space = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  if (rank < 0) {
    H5Dclose(d);
    throw InputError(path + ": dataset " + name + " has an unreadable dataspace (corrupt file)");
  }
  // The extent must fit in the bytes actually stored (files are written uncompressed): a
  // corrupt extent made this allocate terabytes (found by fuzzing,
  // fuzz/regressions/hdf5-huge-extent).
  const hid_t ftype = H5Dget_type(d);
  const size_t tsize = ftype >= 0 ? H5Tget_size(ftype) : 0;
  if (ftype >= 0) H5Tclose(ftype);
  const hsize_t stored = H5Dget_storage_size(d);
  size_t n = 1;
  bool empty = false, fits = tsize > 0;
  for (auto v : dims) empty = empty || v == 0;
  if (empty) {
    n = 0;
  } else {
    for (auto v : dims) {
      if (n > stored / v) {  // also guards the product against overflow
        fits = false;
        break;
      }
      n *= v;
    }
    if (fits && n > stored / tsize) fits = false;
  }
  if (!empty && !fits) {
    H5Dclose(d);
    throw InputError(path + ": dataset " + name + " claims more elements than the file stores (truncated or corrupt)");
  }
  std::vector<T> out(n);
  herr_t st = n ? H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Dclose(d);
  if (st < 0) throw InputError(path + ": cannot read dataset " + name + " (wrong type or truncated)");
  if (shape) shape->assign(dims.begin(), dims.end());
  return out;
}

std::vector<double> H5Reader::doubles(const std::string& name, std::vector<size_t>* shape) const {
  if (!has(name)) fail("dataset " + name + " missing (is this the right kind of file?)");
  return read_dataset<double>(file_, path_, name, H5T_NATIVE_DOUBLE, shape);
}

std::vector<int64_t> H5Reader::ints(const std::string& name, std::vector<size_t>* shape) const {
  if (!has(name)) fail("dataset " + name + " missing (is this the right kind of file?)");
  return read_dataset<int64_t>(file_, path_, name, H5T_NATIVE_INT64, shape);
}

static void check_shape(const std::string& path, const std::string& name,
                        const std::vector<size_t>& got, const std::vector<long>& expect) {
  bool ok = got.size() == expect.size();
  for (size_t i = 0; ok && i < got.size(); ++i)
    ok = expect[i] < 0 || static_cast<long>(got[i]) == expect[i];
  if (ok) return;
  auto fmt = [](auto v) {
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + (static_cast<long>(v[i]) < 0 ? std::string("any") : std::to_string(v[i]));
    return s + ")";
  };
  throw InputError(path + ": dataset " + name + " has shape " + fmt(got) + ", expected " + fmt(expect));
}

std::vector<double> H5Reader::doubles(const std::string& name, const std::vector<long>& expect) const {
  std::vector<size_t> shape;
  auto v = doubles(name, &shape);
  check_shape(path_, name, shape, expect);
  return v;
}

std::vector<int64_t> H5Reader::ints(const std::string& name, const std::vector<long>& expect) const {
  std::vector<size_t> shape;
  auto v = ints(name, &shape);
  check_shape(path_, name, shape, expect);
  return v;
}

std::vector<std::string> H5Reader::strings(const std::string& name) const {
  if (!has(name)) fail("dataset " + name + " missing");
  hid_t d = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
  hid_t space = H5Dget_space(d);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  std::vector<char*> ptrs(n);
  herr_t st = n ? H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) : 0;
  std::vector<std::string> out;
  if (st >= 0)
    for (auto* p : ptrs) out.emplace_back(p ? p : "");
  if (st >= 0 && n) H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptrs.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  if (st < 0) fail("cannot read strings " + name);
  return out;
}

bool H5Reader::has_attr(const std::string& object, const std::string& name) const {
  if (object != "/" && !has(object)) return false;
  return H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

template <class T>
static T read_scalar_attr(const H5Reader& r, long long file, const std::string& object,
                          const std::string& name, hid_t type) {
  if (!r.has_attr(object, name))
    throw InputError(r.path() + ": attribute " + name + " of " + object + " missing");
  hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  T v{};
  herr_t st = H5Aread(a, type, &v);
  H5Aclose(a);
  if (st < 0) throw InputError(r.path() + ": attribute " + name + " of " + object + " has the wrong type");
  return v;
}

double H5Reader::attr_double(const std::string& object, const std::string& name) const {
  return read_scalar_attr<double>(*this, file_, object, name, H5T_NATIVE_DOUBLE);
}

int64_t H5Reader::attr_int(const std::string& object, const std::string& name) const {
  return read_scalar_attr<int64_t>(*this, file_, object, name, H5T_NATIVE_INT64);
}

std::string H5Reader::attr_string(const std::string& object, const std::string& name) const {
  if (!has_attr(object, name)) fail("attribute " + name + " of " + object + " missing");
  hid_t a = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string out;
  if (H5Tget_class(t) != H5T_STRING) {
    H5Tclose(t);
    H5Aclose(a);
    fail("attribute " + name + " of " + object + " is not a string");
  }
  if (H5Tis_variable_str(t) > 0) {
    char* p = nullptr;
    hid_t mt = H5Tcopy(H5T_C_S1);
    H5Tset_size(mt, H5T_VARIABLE);
    H5Tset_cset(mt, H5Tget_cset(t));  // h5py writes UTF-8; HDF5 1.10 will not convert
    if (H5Aread(a, mt, &p) >= 0 && p) {
      out = p;
      H5free_memory(p);
    }
    H5Tclose(mt);
  } else {
    std::vector<char> buf(H5Tget_size(t) + 1, '\0');
    H5Aread(a, t, buf.data());
    out = std::string(buf.data());
  }
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

std::vector<double> H5Reader::attr_doubles(const std::string& object, const std::string& name) const {
  if (!has_attr(object, name)) fail("attribute " + name + " of " + object + " missing");
  hid_t a = H5Aopen_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t s = H5Aget_space(a);
  std::vector<double> v(H5Sget_simple_extent_npoints(s));
  herr_t st = v.empty() ? 0 : H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Sclose(s);
  H5Aclose(a);
  if (st < 0) fail("attribute " + name + " of " + object + " is not numeric");
  return v;
}

static herr_t collect_member(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

std::vector<std::string> H5Reader::members(const std::string& group) const {
  if (!has(group)) fail("group " + group + " missing");
  std::vector<std::string> out;
  hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
  H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_member, &out);
  H5Gclose(g);
  return out;
}

// ---------------------------------------------------------------- sha256 (FIPS 180-4)

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for hashing");
  return sha256(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
}

std::string sha256(const std::string& bytes) {
  static const uint32_t K[64] = {
      0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
      0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
      0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
      0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
      0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
      0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
      0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
      0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
  std::vector<unsigned char> msg(bytes.begin(), bytes.end());
  const uint64_t bits = uint64_t(msg.size()) * 8;
  msg.push_back(0x80);
  while (msg.size() % 64 != 56) msg.push_back(0);
  for (int i = 7; i >= 0; --i) msg.push_back(static_cast<unsigned char>(bits >> (8 * i)));
  uint32_t h[8] = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                   0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  auto rotr = [](uint32_t x, int n) { return (x >> n) | (x << (32 - n)); };
  for (size_t off = 0; off < msg.size(); off += 64) {
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(msg[off + 4 * i]) << 24 | uint32_t(msg[off + 4 * i + 1]) << 16 |
             uint32_t(msg[off + 4 * i + 2]) << 8 | uint32_t(msg[off + 4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      const uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
      const uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (int i = 0; i < 64; ++i) {
      const uint32_t S1 = rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25);
      const uint32_t ch = (e & f) ^ (~e & g);
      const uint32_t t1 = hh + S1 + ch + K[i] + w[i];
      const uint32_t S0 = rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22);
      const uint32_t mj = (a & b) ^ (a & c) ^ (b & c);
      const uint32_t t2 = S0 + mj;
      hh = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  char hex[65];
  for (int i = 0; i < 8; ++i) std::snprintf(hex + 8 * i, 9, "%08x", h[i]);
  return std::string(hex, 64);
}

}  // namespace braid
