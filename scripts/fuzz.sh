#!/bin/sh
# Fuzz the input readers with libFuzzer (issue 10): the YAML config reader, the STL/OBJ
# mesh reader and the HDF5 readers, each for a bounded time.
#   scripts/fuzz.sh [BUILD_DIR] [SECONDS_PER_TARGET]      (make fuzz)
# Seeds come from fuzz/corpus/<target>; the growing corpus stays in BUILD_DIR/corpus.
# A crash leaves BUILD_DIR/artifacts/<target>-crash-*: fix it, then copy the input to
# fuzz/regressions/<target>-<what> (tests/io/test_fuzz_regressions.cpp replays it).
# allocator_may_return_null=1: an absurd malloc returns NULL as glibc does (libhdf5
# handles that as a read error); an absurd new in our code still fails (bad_alloc).
set -eu
BUILD=${1:-build-fuzz}
SECONDS_EACH=${2:-60}
cmake -S fuzz -B "$BUILD" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build "$BUILD" -j "${JOBS:-2}" --target fuzz_config fuzz_mesh fuzz_hdf5
mkdir -p "$BUILD/artifacts"
status=0
for t in config mesh hdf5; do
  mkdir -p "$BUILD/corpus/$t"
  cp -n fuzz/corpus/$t/* "$BUILD/corpus/$t/" 2>/dev/null || true
  echo "fuzz_$t: ${SECONDS_EACH} s"
  if ! ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 "$BUILD/fuzz_$t" -max_total_time="$SECONDS_EACH" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
       -artifact_prefix="$BUILD/artifacts/$t-" "$BUILD/corpus/$t" 2> "$BUILD/fuzz_$t.log"; then
    echo "fuzz_$t: FAILED (see $BUILD/fuzz_$t.log and $BUILD/artifacts/)"
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$BUILD/fuzz_$t.log" || true
done
exit $status
