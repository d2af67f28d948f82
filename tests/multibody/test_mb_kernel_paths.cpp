// The two compiled paths of the dynamics recursion (portable, AVX2) against each other, and
// how Data picks one. Each path is also checked against KDL and the identities on its own:
// ctest runs those suites a second time with PEMO_KERNEL=portable (tests/multibody/CMakeLists).

#include <gtest/gtest.h>

#include <pemo/core/error.hpp>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mb_random_model.hpp"
#include "mb_test_util.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/kernel_path.hpp"
#include "pemo/multibody/urdf.hpp"

namespace pemo::multibody::test {
namespace {

// Sets PEMO_KERNEL for one scope and restores what was there.
class ScopedKernelEnv {
 public:
  explicit ScopedKernelEnv(const char* value) {
    if (const char* old = std::getenv("PEMO_KERNEL")) old_ = old;
    if (value) {
      setenv("PEMO_KERNEL", value, 1);
    } else {
      unsetenv("PEMO_KERNEL");
    }
  }
  ~ScopedKernelEnv() {
    if (old_) {
      setenv("PEMO_KERNEL", old_->c_str(), 1);
    } else {
      unsetenv("PEMO_KERNEL");
    }
  }

 private:
  std::optional<std::string> old_;
};

std::vector<Model> models() {
  std::vector<Model> out;
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 24; ++trial) {
    RandomTreeOptions options;
    options.joints = 1 + trial % 8;
    options.chain = trial % 3 == 0;
    out.push_back(randomModel(rng, options));
  }
  for (int trial = 0; trial < 8; ++trial) {
    out.push_back(loadUrdfString(randomUrdf(rng, 1 + trial % 7), "random.urdf"));
  }
  out.push_back(
      loadUrdf(std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf"));
  const std::string dir = PEMO_ROBOTS_DIR;
  out.push_back(loadUrdf(dir + "/ur5_robot.urdf"));
  out.push_back(loadUrdf(dir + "/talos_left_arm.urdf"));
  LoadOptions panda;  // its fingers mimic each other: lock them
  panda.locked = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  out.push_back(loadUrdf(dir + "/panda.urdf", panda));
  return out;
}

TEST(MultibodyKernelPaths, Avx2AgreesWithPortable) {
  if (!kernelPathAvailable(KernelPath::Avx2)) {
    GTEST_SKIP() << "this build or CPU has no AVX2 path; the portable path is the only one";
  }
  std::mt19937 rng(99);
  for (const Model& model : models()) {
    SCOPED_TRACE(model.source + " with " + std::to_string(model.nq()) + " joints");
    const int n = model.nq();
    const Eigen::VectorXd q = randomVector(rng, n, 3.0), qd = randomVector(rng, n, 2.0),
                          qdd = randomVector(rng, n, 5.0);
    Data portable(model), avx2(model);
    portable.kernel = KernelPath::Portable;
    avx2.kernel = KernelPath::Avx2;
    computeInverseDynamics(model, portable, q, qd, qdd);
    computeInverseDynamics(model, avx2, q, qd, qdd);
    EXPECT_TRUE(nearRelative(avx2.tau, portable.tau, 1e-12));
    for (int k = 0; k < n; ++k) {
      EXPECT_TRUE(nearRelative(avx2.wrench[k], portable.wrench[k], 1e-12)) << "joint " << k;
      EXPECT_TRUE(nearRelative(avx2.Qc[k], portable.Qc[k], 1e-12)) << "joint " << k;
    }
    Data torquesOnly(model);
    torquesOnly.kernel = KernelPath::Avx2;
    computeTorques(model, torquesOnly, q, qd, qdd);
    EXPECT_TRUE(nearRelative(torquesOnly.tau, portable.tau, 1e-12));
    computeNonlinearTerms(model, portable, q, qd);
    computeNonlinearTerms(model, avx2, q, qd);
    EXPECT_TRUE(nearRelative(avx2.nonlinear, portable.nonlinear, 1e-12));
  }
}

TEST(MultibodyKernelPaths, DataTakesTheFastestPathUnlessTheEnvironmentSaysOtherwise) {
  const Model model =
      loadUrdf(std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf");
  const KernelPath fastest =
      kernelPathAvailable(KernelPath::Avx2) ? KernelPath::Avx2 : KernelPath::Portable;
  {
    ScopedKernelEnv env(nullptr);
    EXPECT_EQ(defaultKernelPath(), fastest);
    EXPECT_EQ(Data(model).kernel, fastest);
  }
  {
    ScopedKernelEnv env("portable");
    EXPECT_EQ(Data(model).kernel, KernelPath::Portable);
  }
  {
    ScopedKernelEnv env("sse9");
    try {
      Data data(model);
      FAIL() << "an unknown PEMO_KERNEL was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("PEMO_KERNEL=sse9"), std::string::npos) << e.what();
    }
  }
  EXPECT_STREQ(toString(KernelPath::Portable), "portable");
  EXPECT_STREQ(toString(KernelPath::Avx2), "avx2");
}

TEST(MultibodyKernelPaths, AnUnavailablePathIsAnErrorNotACrash) {
  if (kernelPathAvailable(KernelPath::Avx2)) {
    GTEST_SKIP() << "this CPU runs the AVX2 path, so no path is unavailable here";
  }
  const Model model =
      loadUrdf(std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf");
  Data data(model);
  data.kernel = KernelPath::Avx2;
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model.nq());
  EXPECT_THROW(computeTorques(model, data, z, z, z), InputError);
  ScopedKernelEnv env("avx2");
  EXPECT_THROW(defaultKernelPath(), InputError);
}

}  // namespace
}  // namespace pemo::multibody::test
