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

bool series_kernel_avx4(const ElementRef* const e[4], KernelOut<Pack4>& o) {
  KernelIn<Pack4> in;
  load(e, in);  // here, so that the lanes are put together in AVX registers
  Frame<Pack4> F;
  element_frame_k(in, F);
  Pack4 tha[3], thb[3], ca, da, cb, db;
  if (!local_logs_series(F, tha, ca, da, thb, cb, db)) return false;
  element_tail(in, F, tha, ca, da, thb, cb, db, o);
  return true;
}

}  // namespace braid::beam_kernel
#endif
