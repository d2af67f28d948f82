// Prints the Eigen configuration this project's flags give, without pemo's headers: the consumer
// test compares it with the one pemo recorded to know whether the guard must reject the build.
#include <Eigen/Core>
#include <cstdio>

int main() {
  std::printf("eigen %d.%d.%d align %d static %d malloc %d index %d rowmajor %d\n",
              EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, EIGEN_MAX_ALIGN_BYTES,
              EIGEN_MAX_STATIC_ALIGN_BYTES, EIGEN_MALLOC_ALREADY_ALIGNED,
              static_cast<int>(sizeof(Eigen::Index)), Eigen::MatrixXd::IsRowMajor ? 1 : 0);
  return 0;
}
