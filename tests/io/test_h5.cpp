// HDF5 layer: round trip, kind checks, atomic finish, errors on wrong files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "io/h5.h"

using namespace braid;

TEST(H5, RoundTripAndKind) {
  const std::string p = "test_h5_roundtrip.h5";
  {
    H5Writer w(p, "stent");
    w.write("/nodes/position", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3});
    w.write("/elements/nodes", std::vector<int64_t>{0, 1}, {1, 2});
    w.attr("/", "wire_diameter", 4e-5);
    w.attr("/nodes", "units", "m");
    w.write_strings("/names", {"a", "bb"});
    w.finish();
  }
  H5Reader r(p);
  EXPECT_NO_THROW(r.expect_kind("stent"));
  EXPECT_THROW(r.expect_kind("artery"), InputError);
  std::vector<size_t> shape;
  auto x = r.doubles("/nodes/position", &shape);
  ASSERT_EQ(shape.size(), 2u);
  EXPECT_EQ(shape[1], 3u);
  EXPECT_DOUBLE_EQ(x[5], 6);
  EXPECT_EQ(r.ints("/elements/nodes", std::vector<long>{-1, 2})[1], 1);
  EXPECT_THROW(r.doubles("/nodes/position", std::vector<long>{-1, 4}), InputError);
  EXPECT_DOUBLE_EQ(r.attr_double("/", "wire_diameter"), 4e-5);
  EXPECT_EQ(r.attr_string("/nodes", "units"), "m");
  EXPECT_EQ(r.strings("/names")[1], "bb");
  EXPECT_FALSE(r.has("/missing/group/data"));
  EXPECT_THROW(r.doubles("/missing"), InputError);
  std::remove(p.c_str());
}

TEST(H5, UnfinishedWriterLeavesNothing) {
  const std::string p = "test_h5_unfinished.h5";
  std::remove(p.c_str());
  {
    H5Writer w(p, "simulation");
    w.write("/a", std::vector<double>{1.0});
  }
  EXPECT_FALSE(std::ifstream(p).good());
  EXPECT_FALSE(std::ifstream(p + ".part").good());
}

TEST(H5, NotHdf5OrTruncatedIsInputError) {
  const std::string p = "test_h5_garbage.h5";
  { std::ofstream(p) << "not hdf5"; }
  EXPECT_THROW(H5Reader r(p), InputError);
  EXPECT_THROW(H5Reader r("does_not_exist.h5"), InputError);
  std::remove(p.c_str());
}

TEST(H5, Sha256KnownVector) {
  const std::string p = "test_sha.txt";
  { std::ofstream(p) << "abc"; }
  EXPECT_EQ(file_sha256(p), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  std::remove(p.c_str());
}
