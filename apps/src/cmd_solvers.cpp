// `pemo solvers [NAME]`: the registered backends, the options every backend takes, and with a
// NAME the backend-specific pass-through options that backend accepts.

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "pemo/solvers/registry.hpp"

namespace pemo::app {

void register_solvers(CLI::App& app, Context& ctx);

namespace {

struct SolversArgs {
  std::string name;
  bool json = false;
};

struct CommonOption {
  const char* name;
  const char* type;
  std::string defaultValue;
  const char* description;
};

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::vector<CommonOption> commonOptions() {
  const solvers::SolverOptions defaults;
  return {
      {solvers::options::kTolerance, "number", text(defaults.tolerance),
       "relative optimality tolerance"},
      {solvers::options::kConstraintTolerance, "number", text(defaults.constraintTolerance),
       "absolute violation pemo accepts as feasible"},
      {solvers::options::kMaxIterations, "integer", std::to_string(defaults.maxIterations),
       "iterations (NLopt backends: objective evaluations)"},
      {solvers::options::kMaxWallTime, "number", "inf", "wall-clock limit [s]"},
      {solvers::options::kPrintLevel, "integer", std::to_string(defaults.printLevel),
       "0 silent; backend's own output when > 0"},
      {solvers::options::kRestarts, "integer", std::to_string(defaults.restarts),
       "restarts from a feasible point not certified optimal, tolerance x 1e-4 each"},
  };
}

void printRows(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::cout << (i + 1 < row.size()
                        ? std::string(row[i]).append(width[i] - row[i].size() + 2, ' ')
                        : row[i]);
    }
    std::cout << "\n";
  }
}

void listBackends(bool json) {
  if (json) {
    nlohmann::json out;
    for (const auto& name : solvers::solverNames()) {
      const auto solver = solvers::makeSolver(name);
      out["solvers"].push_back({{"name", name},
                                {"equalities", solver->supportsEqualities()},
                                {"backend_options", solver->backendOptions().size()}});
    }
    for (const auto& o : commonOptions()) {
      out["options"].push_back({{"name", o.name},
                                {"type", o.type},
                                {"default", o.defaultValue},
                                {"description", o.description}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::vector<std::vector<std::string>> rows = {{"SOLVER", "EQUALITIES", "BACKEND OPTIONS"}};
  for (const auto& name : solvers::solverNames()) {
    const auto solver = solvers::makeSolver(name);
    const auto options = solver->backendOptions();
    const std::string prefix = options.empty() ? "" : options.front().name.substr(0, 6);
    rows.push_back(
        {name, solver->supportsEqualities() ? "yes" : "no",
         std::to_string(options.size()) + " (" + prefix + "*, see 'pemo solvers " + name + "')"});
  }
  printRows(rows);
  std::cout << "\n";
  std::vector<std::vector<std::string>> common = {{"OPTION", "TYPE", "DEFAULT", "MEANING"}};
  for (const auto& o : commonOptions()) {
    common.push_back({o.name, o.type, o.defaultValue, o.description});
  }
  printRows(common);
}

void listBackendOptions(const std::string& name, bool json) {
  const auto solver = solvers::makeSolver(name);  // InputError listing the names if unknown
  const auto options = solver->backendOptions();
  if (json) {
    nlohmann::json out = {{"name", name}, {"equalities", solver->supportsEqualities()}};
    out["backend_options"] = nlohmann::json::array();
    for (const auto& o : options) {
      out["backend_options"].push_back({{"name", o.name},
                                        {"type", o.type},
                                        {"default", o.defaultValue},
                                        {"description", o.description}});
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::vector<std::vector<std::string>> rows = {{"OPTION", "TYPE", "DEFAULT", "MEANING"}};
  for (const auto& o : options) rows.push_back({o.name, o.type, o.defaultValue, o.description});
  printRows(rows);
}

}  // namespace

void register_solvers(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<SolversArgs>();
  auto* cmd = app.add_subcommand("solvers", "List the solver backends and their options");
  cmd->add_option("name", args->name, "A backend whose pass-through options to list")
      ->type_name("NAME");
  cmd->add_flag("--json", args->json, "Print as JSON on stdout");
  cmd->footer(
      "Backend options are given as ipopt.<name>=value or nlopt.<name>=value and are checked "
      "before the solve; options of another backend are ignored.");
  cmd->callback([args, &ctx] {
    if (args->name.empty())
      listBackends(args->json);
    else
      listBackendOptions(args->name, args->json);
    ctx.exitStatus = 0;
  });
}

}  // namespace pemo::app
