// What `pemo plugins` and `pemo solvers` list, as Python data.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "pemo/solvers/registry.hpp"
#include "pemo/tasks/cost_plugin_search.hpp"

namespace pemo::python {

void registerCatalog(py::module_& m) {
  m.def(
      "plugins",
      [] {
        py::list out;
        for (const auto& p : tasks::listCostPlugins({})) {
          py::dict d;
          d["name"] = p.name;
          d["version"] = p.version;
          d["path"] = p.path;
          d["ok"] = p.ok;
          d["status"] = p.status;
          d["shadowed"] = p.shadowed;
          d["fingerprint"] = p.fingerprint;
          out.append(d);
        }
        return out;
      },
      "Cost plugins found in the search folders (PEMO_PLUGIN_PATH, the build tree, the "
      "install): dicts with name, version, path, ok, status, shadowed, fingerprint.");
  m.def(
      "backends",
      [] {
        py::dict out;
        for (const auto& name : solvers::solverNames()) {
          const auto solver = solvers::makeSolver(name);
          py::list options;
          for (const auto& o : solver->backendOptions()) {
            py::dict d;
            d["name"] = o.name;
            d["type"] = o.type;
            d["default"] = o.defaultValue;
            d["description"] = o.description;
            options.append(d);
          }
          py::dict b;
          b["equalities"] = solver->supportsEqualities();
          b["options"] = options;
          out[name.c_str()] = b;
        }
        return out;
      },
      "Registered solver backends: {name: {\"equalities\": bool, \"options\": [{name, type, "
      "default, description}]}}; the common options are in pemo.COMMON_OPTIONS.");
}

}  // namespace pemo::python
