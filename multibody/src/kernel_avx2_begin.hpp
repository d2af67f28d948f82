// No include guard: opens a region whose functions are compiled for AVX2 and FMA, with
// products and sums fused (Clang fuses within an expression by default; GCC's ISO mode does
// not); close it with kernel_avx2_end.hpp. Include every header the region needs before it,
// so that only the code written inside gets the target.
#ifndef EIGEN_WORLD_VERSION
// Eigen fixes its alignment and allocator where <Eigen/Core> is first included; under GCC's
// target pragma it would see AVX and disagree with the rest of pemo (pemo/core/eigen_abi.hpp).
#error "include <Eigen/Core> before kernel_avx2_begin.hpp"
#endif
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#pragma GCC optimize("fp-contract=fast")
#endif
