// The four-lane instance of the beam kernel (beam_kernel.h).  The only file compiled
// with -mavx (solver/CMakeLists.txt); beam_element.cpp calls it only where the CPU has
// AVX.  It includes no Eigen and no other inline code shared with other files.
#include "core/beam_kernel.h"

#if defined(BRAID_PACK2) && defined(BRAID_AVX4_KERNEL)
#if !defined(__AVX__)
#error "beam_kernel_avx.cpp must be compiled with -mavx"
#endif
#if defined(__FMA__)
#error "beam_kernel_avx.cpp must be compiled without FMA (results must equal the scalar kernel's)"
#endif

namespace braid::beam_kernel {

// The inputs are loaded here too, so that the lanes are put together in AVX registers.
bool series_kernel_avx4(const ElementRef* const e[4], KernelOut<Pack4>& o) { return series_kernel(e, o); }

}  // namespace braid::beam_kernel
#endif
