// The four-lane build of the corrector's component loop (corrector_loop.h), compiled with
// -mavx and without FMA (solver/CMakeLists.txt); integrator.cpp calls it only where the CPU
// has AVX.  It includes no Eigen and no other inline code shared with other files.
#include "core/corrector_loop.h"

#if defined(BRAID_AVX4_KERNEL)
#if !defined(__AVX__)
#error "corrector_avx.cpp must be compiled with -mavx"
#endif
#if defined(__FMA__)
#error "corrector_avx.cpp must be compiled without FMA (results must equal the baseline build's)"
#endif
#endif

namespace braid::corrector {

void components_avx(const Arrays& a, const Coefficients& c, int m, double& check_force, double& check_state) {
  components(a, c, m, check_force, check_state);
}

}  // namespace braid::corrector
