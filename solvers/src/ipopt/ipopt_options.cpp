#include "ipopt_options.hpp"

#include <dlfcn.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include <IpRegOptions.hpp>

#include "ldl_slot.hpp"
#include "pemo/core/error.hpp"

namespace pemo::solvers::detail {

namespace {

Ipopt::SmartPtr<Ipopt::RegisteredOptions> registeredOptions() {
  static const Ipopt::SmartPtr<Ipopt::RegisteredOptions> options = [] {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false, false);
    return app->RegOptions();
  }();
  return options;
}

Ipopt::SmartPtr<const Ipopt::RegisteredOption> lookup(Ipopt::RegisteredOptions& registered,
                                                      const std::string& name) {
  Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = registered.GetOption(name);
  if (!Ipopt::IsValid(option)) {
    throw InputError("unknown solver option 'ipopt." + name +
                     "' (not an Ipopt 3.11 option; 'pemo solvers ipopt' lists them)");
  }
  return option;
}

void bad(const std::string& name, const std::string& value, const std::string& why) {
  throw InputError("solver option 'ipopt." + name + "': '" + value + "' " + why);
}

double toNumber(const std::string& name, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE || std::isnan(v)) {
    bad(name, value, "is not a number");
  }
  return v;
}

Ipopt::Index toInteger(const std::string& name, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L) {
    bad(name, value, "is not an integer");
  }
  return static_cast<Ipopt::Index>(v);
}

// Ipopt ends the process (exit) when a routine of its HSL loader finds no HSL library, so
// options that need one are refused unless libhsl.so has the routine. The library is looked at
// with dlopen, not with Ipopt's LSL_loadHSL: that would replace the routines in Ipopt's MA27 slot,
// which hold pemo's solver, also under a solve running in another thread.
bool hslHas(const char* routine) {
  void* library = dlopen("libhsl.so", RTLD_LAZY | RTLD_LOCAL);
  if (library == nullptr) return false;
  const bool found = dlsym(library, (std::string(routine) + "_").c_str()) != nullptr ||
                     dlsym(library, routine) != nullptr;
  dlclose(library);
  return found;
}

// pemo's linear solver and the HSL routines that clash with it; true when handled.
bool checkPemoSpecific(const std::string& name, const std::string& value) {
  if (name == kLinearSolver && value == kPemoLinearSolver) return true;
  if (name == kLinearSolver && value == "ma27") {
    bad(name, value,
        "is taken: pemo puts its own LDLᵀ into Ipopt's MA27 slot; choose 'pemo' for it (or "
        "'mumps')");
  }
  if (name == kLinearSystemScaling && value == "mc19" && !hslHas("mc19ad")) {
    bad(name, value, "needs HSL's MC19, and no HSL library (libhsl.so) provides it here");
  }
  return false;
}

}  // namespace

bool usesPemoLinearSolver(const SolverOptions& options) {
  if (const std::string* chosen = options.backendOption(options::kIpoptPrefix, kLinearSolver))
    return *chosen == kPemoLinearSolver;
  for (const IpoptDefault& d : kIpoptDefaults) {
    if (std::string(d.name) == kLinearSolver) return std::string(d.value) == kPemoLinearSolver;
  }
  return false;
}

void checkPemoLinearSolverOptions(const SolverOptions& options) {
  if (!usesPemoLinearSolver(options)) return;
  const std::string* scaling = options.backendOption(options::kIpoptPrefix, kLinearSystemScaling);
  if (scaling != nullptr && *scaling == "mc19") {
    bad(kLinearSystemScaling, *scaling,
        "scales for HSL's solvers, not for pemo's (ipopt.linear_solver: pemo); with mc19 Ipopt "
        "would load HSL over it");
  }
}

std::mutex& ipoptMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<OptionInfo> ipoptOptionList() {
  std::vector<OptionInfo> list;
  for (const auto& [name, option] : registeredOptions()->RegisteredOptionsList()) {
    OptionInfo info;
    info.name = "ipopt." + name;
    info.description = option->ShortDescription();
    std::ostringstream value;
    switch (option->Type()) {
      case Ipopt::OT_Number:
        info.type = "number";
        value << option->DefaultNumber();
        break;
      case Ipopt::OT_Integer:
        info.type = "integer";
        value << option->DefaultInteger();
        break;
      case Ipopt::OT_String:
        info.type = "string";
        value << option->DefaultString();
        break;
      case Ipopt::OT_Unknown:
        info.type = "unknown";
        break;
    }
    info.defaultValue = value.str();
    if (name == kLinearSolver) {
      info.description += " pemo adds '" + std::string(kPemoLinearSolver) +
                          "', its own sparse LDLᵀ for KKT systems, in the slot of ma27 "
                          "(docs/solvers.md).";
    }
    for (const IpoptDefault& d : kIpoptDefaults) {
      if (name == d.name) {
        info.defaultValue = d.value;
        info.description += " (pemo's default; Ipopt's is " + value.str() + ")";
      }
    }
    list.push_back(info);
  }
  return list;
}

void checkIpoptOption(const std::string& name, const std::string& value) {
  if (checkPemoSpecific(name, value)) return;
  const auto option = lookup(*registeredOptions(), name);
  switch (option->Type()) {
    case Ipopt::OT_Number:
      if (!option->IsValidNumberSetting(toNumber(name, value))) bad(name, value, "is out of range");
      return;
    case Ipopt::OT_Integer:
      if (!option->IsValidIntegerSetting(toInteger(name, value))) {
        bad(name, value, "is out of range");
      }
      return;
    case Ipopt::OT_String:
      if (!option->IsValidStringSetting(value)) bad(name, value, "is not an accepted value");
      return;
    case Ipopt::OT_Unknown:
      bad(name, value, "has an option type pemo cannot set");
  }
}

void setIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                    const std::string& value) {
  if (checkPemoSpecific(name, value)) {
    app.Options()->SetStringValue(kLinearSolver, "ma27");
    return;
  }
  // The application's own registry: the shared one may need ipoptMutex(), which the caller holds.
  const auto option = lookup(*app.RegOptions(), name);
  bool ok = false;
  switch (option->Type()) {
    case Ipopt::OT_Number:
      ok = app.Options()->SetNumericValue(name, toNumber(name, value));
      break;
    case Ipopt::OT_Integer:
      ok = app.Options()->SetIntegerValue(name, toInteger(name, value));
      break;
    case Ipopt::OT_String:
      ok = app.Options()->SetStringValue(name, value);
      break;
    case Ipopt::OT_Unknown:
      break;
  }
  if (!ok) bad(name, value, "was refused by Ipopt");
}

}  // namespace pemo::solvers::detail
