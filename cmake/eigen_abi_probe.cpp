// Compiled, never run, by cmake/PemoEigenAbi.cmake with the flags pemo's libraries get: the
// settings Eigen derives from those flags are spelled out as digits in a string that CMake reads
// back from the object file (so this works for any compiler, and when cross-compiling).
#include <Eigen/Core>

#define PEMO_DIGITS(x) char('0' + (x) / 100 % 10), char('0' + (x) / 10 % 10), char('0' + (x) % 10)

extern const char pemoEigenAbi[];
// Kept by hand: the tag, then Eigen's version and the five ABI values.
// clang-format off
const char pemoEigenAbi[] = {
    'P', 'E', 'M', 'O', '_', 'E', 'I', 'G', 'E', 'N', '_', 'A', 'B', 'I', ':',
    PEMO_DIGITS(EIGEN_WORLD_VERSION), ':', PEMO_DIGITS(EIGEN_MAJOR_VERSION), ':',
    PEMO_DIGITS(EIGEN_MINOR_VERSION), ':', PEMO_DIGITS(EIGEN_MAX_ALIGN_BYTES), ':',
    PEMO_DIGITS(EIGEN_MAX_STATIC_ALIGN_BYTES), ':', PEMO_DIGITS(EIGEN_MALLOC_ALREADY_ALIGNED), ':',
    PEMO_DIGITS(sizeof(Eigen::Index)), ':', PEMO_DIGITS(Eigen::MatrixXd::IsRowMajor ? 1 : 0),
    '\0'};
// clang-format on

// The widest instruction set Eigen vectorizes with: reported in the guard's message only, since
// vectorization alone does not change a type's layout (the alignment values above do).
#if defined(EIGEN_VECTORIZE_AVX512)
#define PEMO_EIGEN_SIMD "AVX-512"
#elif defined(EIGEN_VECTORIZE_AVX2)
#define PEMO_EIGEN_SIMD "AVX2"
#elif defined(EIGEN_VECTORIZE_AVX)
#define PEMO_EIGEN_SIMD "AVX"
#elif defined(EIGEN_VECTORIZE_SSE2)
#define PEMO_EIGEN_SIMD "SSE2"
#elif defined(EIGEN_VECTORIZE_NEON)
#define PEMO_EIGEN_SIMD "NEON"
#elif defined(EIGEN_VECTORIZE)
#define PEMO_EIGEN_SIMD "vectorized"
#else
#define PEMO_EIGEN_SIMD "not vectorized"
#endif
extern const char pemoEigenSimd[];
const char pemoEigenSimd[] = "PEMO_EIGEN_SIMD:" PEMO_EIGEN_SIMD;
