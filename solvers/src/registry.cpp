#include "pemo/solvers/registry.hpp"

#include <map>
#include <mutex>

#include "builtin_solvers.hpp"
#include "pemo/core/error.hpp"

namespace pemo::solvers {

namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, SolverFactory> factories{
      {"slsqp", detail::makeSlsqpSolver},
      {"mma", detail::makeMmaSolver},
      {"ccsaq", detail::makeCcsaqSolver},
      {"ipopt", detail::makeIpoptSolver},
  };
};

Registry& registry() {
  static Registry instance;
  return instance;
}

}  // namespace

std::unique_ptr<Solver> makeSolver(const std::string& name) {
  SolverFactory factory;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.factories.find(name);
    if (it != r.factories.end()) factory = it->second;
  }
  if (!factory) {
    std::string known;
    for (const std::string& n : solverNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown solver '" + name + "' (known: " + known + ")");
  }
  return factory();
}

std::vector<std::string> solverNames() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& entry : r.factories) names.push_back(entry.first);
  return names;
}

void registerSolver(const std::string& name, SolverFactory factory) {
  if (name.empty() || !factory) throw InputError("registerSolver: empty name or factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[name] = std::move(factory);
}

}  // namespace pemo::solvers
