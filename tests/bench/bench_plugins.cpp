// Cost of one plugin call through the C ABI (size checks, gradient zeroing, finiteness checks
// included): it runs at every sample of every objective and gradient evaluation.
#include <benchmark/benchmark.h>

#include <string>

#include "pemo/tasks/cost_plugin.hpp"

namespace {

pemo::tasks::CostModelInfo arm(int nq) {
  pemo::tasks::CostModelInfo m;
  for (int j = 0; j < nq; ++j) m.jointNames.push_back("j" + std::to_string(j));
  m.jointRotation.assign(nq, Eigen::Matrix3d::Identity());
  m.jointFrameFixed.assign(nq, false);
  m.jointFrameFixed[0] = true;
  return m;
}

void BM_PluginRunning(benchmark::State& state, const char* name) {
  const int nq = static_cast<int>(state.range(0));
  auto cost = pemo::tasks::CostInstance::create(
      pemo::tasks::CostLibrary::load(std::string(PEMO_BENCH_PLUGIN_DIR) + "/pemo_cost_" + name +
                                     ".so"),
      "", arm(nq));
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  sample.tau.setLinSpaced(nq, -3.0, 5.0);
  sample.wrench.setConstant(1.5);
  for (auto _ : state) {
    sample.t += 1e-9;
    benchmark::DoNotOptimize(cost->running(sample, grad));
    benchmark::ClobberMemory();
  }
}

BENCHMARK_CAPTURE(BM_PluginRunning, time_optimal, "time_optimal")->Arg(3)->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, joint_load, "joint_load")->Arg(3)->Arg(7);
BENCHMARK_CAPTURE(BM_PluginRunning, vertical_torque, "vertical_torque")->Arg(3)->Arg(7);

}  // namespace

BENCHMARK_MAIN();
