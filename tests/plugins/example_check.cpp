// Loads the out-of-tree min_effort plugin (argv[1]) with pemo's loader and checks its value and
// gradient on a sample computed by hand: tau = (1, -2, 3), weights (1, 1, 2) ->
// L = 1 + 4 + 18 = 23, dL/dtau = (2, -4, 12). Prints "min_effort ok" on success.
#include <cmath>
#include <exception>
#include <iostream>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/tasks/cost_plugin.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plugin_example_check PLUGIN.so\n";
    return 2;
  }
  try {
    pemo::tasks::CostModelInfo model;
    model.jointNames = {"a", "b", "c"};
    model.jointRotation.assign(3, Eigen::Matrix3d::Identity());
    model.jointFrameFixed = {true, false, false};
    const auto library = pemo::tasks::CostLibrary::load(argv[1]);
    auto cost = pemo::tasks::CostInstance::create(library, R"({"weights": [1, 1, 2]})", model);
    auto sample = cost->makeSample();
    auto grad = cost->makeGradient();
    sample.t = 0.3;
    sample.q << 0.1, 0.2, 0.3;
    sample.tau << 1.0, -2.0, 3.0;
    const double value = cost->running(sample, grad);
    const Eigen::Vector3d expected(2.0, -4.0, 12.0);
    if (library->name() != "min_effort" || std::abs(value - 23.0) > 1e-12 ||
        (grad.tau - expected).norm() > 1e-12 || grad.q.norm() != 0.0) {
      std::cerr << "min_effort wrong: name " << library->name() << ", L = " << value
                << ", dL/dtau = " << grad.tau.transpose() << "\n";
      return 1;
    }
    bool rejected = false;
    try {
      pemo::tasks::CostInstance::create(library, R"({"weigths": [1, 1, 2]})", model);
    } catch (const pemo::Error& e) {
      rejected = std::string(e.what()).find("weigths") != std::string::npos;
    }
    if (!rejected) {
      std::cerr << "min_effort accepted a misspelt parameter\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  std::cout << "min_effort ok\n";
  return 0;
}
