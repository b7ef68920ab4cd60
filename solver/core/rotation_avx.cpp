// The four-lane build of the rotation matrices of four orientations (rotation_lanes.h),
// compiled with -mavx and without FMA (solver/CMakeLists.txt); called only where the CPU
// has AVX.  It includes no Eigen and no other inline code shared with other files.
#include "core/rotation_lanes.h"

#if defined(BRAID_AVX4_KERNEL)
#if !defined(__AVX__)
#error "rotation_avx.cpp must be compiled with -mavx"
#endif
#if defined(__FMA__)
#error "rotation_avx.cpp must be compiled without FMA (results must equal the baseline build's)"
#endif
#endif

namespace braid::lanes {

void matrices4_avx(const double* q, double* const out[4]) { matrices4(q, out); }

}  // namespace braid::lanes
