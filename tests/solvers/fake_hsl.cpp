// A stand-in for HSL's libhsl.so, for test_solvers_hsl_slot: MC19AD that leaves the matrix
// unscaled, and MA27 routines that only count their calls and fail. Ipopt's loader takes every
// routine it finds in libhsl.so, MA27's too, whenever it loads the library.
#include <algorithm>

extern "C" {

int pemo_fake_hsl_ma27_calls = 0;

void mc19ad_(int* n, int*, double*, int*, int*, float* r, float* c, float*) {
  std::fill(r, r + *n, 0.0f);  // log scale factors: exp(0) = 1
  std::fill(c, c + *n, 0.0f);
}

void ma27id_(int*, double*) {
  ++pemo_fake_hsl_ma27_calls;
}

void ma27ad_(int*, int*, const int*, const int*, int*, int*, int*, int*, int*, int*, int*, double*,
             int* info, double*) {
  ++pemo_fake_hsl_ma27_calls;
  info[0] = -1;
}

void ma27bd_(int*, int*, const int*, const int*, double*, int*, int*, int*, int*, int*, int*, int*,
             int*, double*, int* info) {
  ++pemo_fake_hsl_ma27_calls;
  info[0] = -1;
}

void ma27cd_(int*, double*, int*, int*, int*, double*, int*, double*, int*, int*, int*, double*) {
  ++pemo_fake_hsl_ma27_calls;
}
}
