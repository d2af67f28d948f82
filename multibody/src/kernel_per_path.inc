// Compiles the kernel source named by PEMO_KERNEL_SOURCE once per lane layout: in
// detail::portable with PortableLanes and, where the build has the AVX2 path, in detail::avx2
// with Avx2Lanes inside the AVX2 target region. Include it inside namespace pemo::multibody,
// after lanes_portable.hpp, lanes_avx2.hpp and every header the kernel needs. No include guard:
// a .cpp includes it once per kernel source.

namespace detail::portable {
namespace {
using Lanes = PortableLanes;
#include PEMO_KERNEL_SOURCE
}  // namespace
}  // namespace detail::portable

#if PEMO_HAVE_AVX2_PATH
#include "kernel_avx2_begin.hpp"
namespace detail::avx2 {
namespace {
using Lanes = Avx2Lanes;
#include PEMO_KERNEL_SOURCE
}  // namespace
}  // namespace detail::avx2
#include "kernel_avx2_end.hpp"
#endif

#undef PEMO_KERNEL_SOURCE
