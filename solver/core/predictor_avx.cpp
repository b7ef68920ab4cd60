// The four-lane build of the predictor's loops (predictor_loop.h), compiled with -mavx and
// without FMA (solver/CMakeLists.txt); integrator.cpp calls it only where the CPU has AVX.
// It includes no Eigen and no other inline code shared with other files.
#include "core/predictor_loop.h"

#if defined(BRAID_AVX4_KERNEL)
#if !defined(__AVX__)
#error "predictor_avx.cpp must be compiled with -mavx"
#endif
#if defined(__FMA__)
#error "predictor_avx.cpp must be compiled without FMA (results must equal the baseline build's)"
#endif
#endif

namespace braid::predictor {

void translations_avx(const Arrays& a, const Coefficients& c, int m, double& check) { translations(a, c, m, check); }

int rotations_avx(const Arrays& a, const Coefficients& c, int n, double& check) { return rotations(a, c, n, check); }

}  // namespace braid::predictor
