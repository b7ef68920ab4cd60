// The four-lane build of the centerline projection's trials (centerline_lanes.h),
// compiled with -mavx and without FMA (solver/CMakeLists.txt); centerline.cpp calls it
// only where the CPU has AVX.  It includes no Eigen and no other inline code shared with
// other files.
#include "core/centerline_lanes.h"

#if defined(BRAID_AVX4_KERNEL)
#if !defined(__AVX__)
#error "centerline_avx.cpp must be compiled with -mavx"
#endif
#if defined(__FMA__)
#error "centerline_avx.cpp must be compiled without FMA (results must equal the baseline build's)"
#endif
#endif

namespace braid::centerline_lanes {

void trials3_avx(const double* soa, long stride, int first, const double* x, double* t, double* d2) {
  trials3(soa, stride, first, x, t, d2);
}

}  // namespace braid::centerline_lanes
