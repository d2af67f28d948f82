// Cost of one plugin call through the C ABI (size checks, gradient zeroing, finiteness checks
// included): it runs at every sample of every objective and gradient evaluation. The
// effort_power pair is one cost with automatic (examples/plugins) and hand-written derivatives
// (tests/plugins), the price of the autodiff helper. Last, whole NLP evaluations with a cost
// on link kinematics.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "pemo/tasks/cost_plugin.hpp"
#include "pemo/tasks/point_to_point.hpp"
#include "pemo/tasks/task.hpp"

namespace {

pemo::tasks::CostModelInfo arm(int nq) {
  pemo::tasks::CostModelInfo m;
  for (int j = 0; j < nq; ++j) m.jointNames.push_back("j" + std::to_string(j));
  m.jointRotation.assign(nq, Eigen::Matrix3d::Identity());
  m.jointFrameFixed.assign(nq, false);
  m.jointFrameFixed[0] = true;
  m.effort = Eigen::VectorXd::Constant(nq, 100.0);
  m.velocity = Eigen::VectorXd::Constant(nq, 5.0);
  return m;
}

std::unique_ptr<pemo::tasks::CostInstance> load(const char* dir, const char* name, int nq) {
  return pemo::tasks::CostInstance::create(
      pemo::tasks::CostLibrary::load(std::string(dir) + "/pemo_cost_" + name + ".so"), "", arm(nq));
}

const char* const kBundled = PEMO_BENCH_PLUGIN_DIR;
const char* const kTests = PEMO_BENCH_TEST_PLUGIN_DIR;

void BM_PluginRunning(benchmark::State& state, const char* dir, const char* name) {
  const int nq = static_cast<int>(state.range(0));
  auto cost = load(dir, name, nq);
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  sample.tau.setLinSpaced(nq, -3.0, 5.0);
  sample.qd.setLinSpaced(nq, -1.0, 2.0);
  sample.wrench.setConstant(1.5);
  for (auto _ : state) {
    sample.t += 1e-9;
    benchmark::DoNotOptimize(cost->running(sample, grad));
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_PluginRunning, time_optimal, kBundled, "time_optimal")->Arg(3)->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, joint_load, kBundled, "joint_load")->Arg(3)->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, vertical_torque, kBundled, "vertical_torque")->Arg(3)->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, effort_power_hand, kTests, "test_effort_power_hand")
    ->Arg(3)
    ->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, effort_power_autodiff, kTests, "effort_power")->Arg(3)->Arg(7);

// The second derivatives the exact Hessian asks for at every sample.
void BM_PluginHessian(benchmark::State& state, const char* dir, const char* name) {
  const int nq = static_cast<int>(state.range(0));
  auto cost = load(dir, name, nq);
  auto sample = cost->makeSample();
  sample.tau.setLinSpaced(nq, -3.0, 5.0);
  sample.qd.setLinSpaced(nq, -1.0, 2.0);
  const int nz = pemo::tasks::sampleDimension(sample);
  Eigen::MatrixXd hess(nz, nz);
  for (auto _ : state) {
    sample.t += 1e-9;
    benchmark::DoNotOptimize(cost->secondDerivatives(true, sample, hess));
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_PluginHessian, effort_power_hand, kTests, "test_effort_power_hand")
    ->Arg(3)
    ->Arg(7);
BENCHMARK_CAPTURE(BM_PluginHessian, effort_power_autodiff, kTests, "effort_power")->Arg(3)->Arg(7);

// A cost on link kinematics inside the whole NLP (ur5, 100 samples): the tool-point
// acceleration cost, for which pemo computes the point's kinematics and their derivatives at
// every sample (and, for the exact Hessian, differences their Jacobian), against joint_load on
// the same motion.
enum class Pass { Derivatives, Hessian };

void BM_ProblemEvaluation(benchmark::State& state, const char* problem, Pass pass) {
  auto task = pemo::tasks::loadTask(std::string(PEMO_BENCH_EXAMPLES_DIR) + "/robots/" + problem);
  pemo::tasks::PointToPointProblem nlp(task.model, task.spec, *task.cost);
  const Eigen::VectorXd x = nlp.initialGuess();
  Eigen::VectorXd grad(nlp.numVariables());
  Eigen::VectorXd jac(static_cast<Eigen::Index>(nlp.jacobianStructure().size()));
  Eigen::VectorXd hess(static_cast<Eigen::Index>(nlp.hessianStructure().size()));
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(nlp.numConstraints(), 0.5);
  Eigen::VectorXd at = x;
  for (auto _ : state) {
    at[0] += 1e-12;  // a new point every time: nothing cached
    nlp.evalDerivatives(at, grad, jac);
    if (pass == Pass::Hessian) nlp.evalHessian(at, 1.0, lambda, hess);
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_ProblemEvaluation, joint_load_derivatives, "ur5_joint_load.yaml",
                  Pass::Derivatives)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ProblemEvaluation, tool_acceleration_derivatives, "ur5_tool_acceleration.yaml",
                  Pass::Derivatives)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ProblemEvaluation, joint_load_hessian, "ur5_joint_load.yaml", Pass::Hessian)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ProblemEvaluation, tool_acceleration_hessian, "ur5_tool_acceleration.yaml",
                  Pass::Hessian)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
