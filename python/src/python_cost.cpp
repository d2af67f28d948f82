// Costs written in Python, used like a plugin: this extension module is itself a cost plugin
// library (it exports pemo_cost_plugin_entry), so a Python cost goes through the same loader,
// ABI checks, CostInstance and error handling as a compiled one. Its parameters name a Python
// object by a handle from the registry below; every call into Python takes the GIL.

#include <dlfcn.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "pemo/core/error.hpp"
#include "pemo/tasks/cost_abi.h"
#include "pemo/tasks/cost_sdk.hpp"

namespace pemo::python {
namespace {

/// Python cost objects by handle. Only touched with the GIL held. Never destroyed: it may hold
/// Python objects when the interpreter has already finalized.
std::map<long long, py::object>& registry() {
  static auto* objects = new std::map<long long, py::object>;
  return *objects;
}

/// A handle registered for as long as this object lives (Problem and solve() keep one).
class CostHandle {
 public:
  explicit CostHandle(py::object cost) {
    const py::object running = py::getattr(cost, "running", py::none());
    if (running.is_none() || !PyCallable_Check(running.ptr()))
      throw InputError("cost: a Python cost is an object with a method running(sample)");
    static long long next = 1;
    id_ = next++;
    registry()[id_] = std::move(cost);
  }
  ~CostHandle() { registry().erase(id_); }
  CostHandle(const CostHandle&) = delete;
  CostHandle& operator=(const CostHandle&) = delete;
  long long id() const { return id_; }

 private:
  long long id_ = 0;
};

std::string& pluginPath() {
  static std::string path;
  return path;
}

/// What a sample looks like to Python: t [s]; q, qd, qdd, tau (N,); wrench (len(wrench_joints), 6).
struct PySample {
  double t = 0.0;
  Array q, qd, qdd, tau, wrench;
};

/// The object behind the ABI's opaque pointer.
struct Instance {
  py::object cost;
  uint32_t nq = 0;
  std::vector<std::string> wrenchNames;
  std::vector<const char*> wrenchNamePtrs;
  bool hasTerminal = false;
};

/// Runs @p f with the GIL held; a Python or C++ exception becomes the error text.
template <class F>
int guarded(char* err, std::size_t len, F&& f) noexcept {
  py::gil_scoped_acquire gil;
  try {
    f();
    return PEMO_COST_OK;
  } catch (const std::exception& e) {  // py::error_already_set too: its text is the Python one
    sdk::detail::writeError(err, len, e.what());
  } catch (...) {
    sdk::detail::writeError(err, len, "unknown exception");
  }
  return PEMO_COST_ERROR;
}

Array copyArray(const double* data, std::initializer_list<py::ssize_t> shape) {
  Array out = newArray(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

/// Copies gradient entry @p key (of @p shape) from the dict into @p out.
void readPartial(const py::dict& grad, const char* key, std::initializer_list<py::ssize_t> shape,
                 double* out) {
  if (!grad.contains(key)) return;
  const Array a = Array::ensure(grad[key]);
  if (!a) throw InputError(std::string("partial '") + key + "' is not an array of numbers");
  const std::vector<py::ssize_t> want(shape);
  bool ok = a.ndim() == static_cast<py::ssize_t>(want.size());
  for (std::size_t d = 0; ok && d < want.size(); ++d)
    ok = a.shape(static_cast<py::ssize_t>(d)) == want[d];
  if (!ok) {
    std::string text;
    for (auto s : want) text += (text.empty() ? "" : ", ") + std::to_string(s);
    throw InputError(std::string("partial '") + key + "' must have shape (" + text +
                     (want.size() == 1 ? ",)" : ")"));
  }
  std::copy(a.data(), a.data() + a.size(), out);
}

/// Calls running or terminal; the result is a number or (number, {partial name: array}).
int evaluate(const char* method, void* self, const pemo_cost_sample* s, double* value,
             pemo_cost_sample_grad* g, char* err, std::size_t len) {
  return guarded(err, len, [&] {
    const auto& in = *static_cast<Instance*>(self);
    const py::ssize_t nq = in.nq, nw = static_cast<py::ssize_t>(in.wrenchNames.size());
    if (!s || s->nq != in.nq || static_cast<py::ssize_t>(s->n_wrench) != nw)
      throw InputError("sample does not match the cost's sizes");
    auto sample = std::make_unique<PySample>();
    sample->t = s->t;
    sample->q = copyArray(s->q, {nq});
    sample->qd = copyArray(s->qd, {nq});
    sample->qdd = copyArray(s->qdd, {nq});
    sample->tau = copyArray(s->tau, {nq});
    sample->wrench = copyArray(s->wrench, {nw, 6});
    const py::object result = in.cost.attr(method)(py::cast(std::move(sample)));
    py::object number = result;
    if (py::isinstance<py::tuple>(result)) {
      const auto pair = result.cast<py::tuple>();
      if (pair.size() != 2)
        throw InputError(std::string(method) + " returned a tuple of " +
                         std::to_string(pair.size()) + ", not (value, partials)");
      number = pair[0];
      if (!pair[1].is_none()) {
        if (!py::isinstance<py::dict>(pair[1]))
          throw InputError(std::string(method) + ": partials must be a dict");
        const auto grad = pair[1].cast<py::dict>();
        for (const auto& item : grad) {
          const std::string key = py::str(item.first);
          if (key != "t" && key != "q" && key != "qd" && key != "qdd" && key != "tau" &&
              key != "wrench")
            throw InputError(std::string(method) + ": unknown partial '" + key +
                             "' (known: t, q, qd, qdd, tau, wrench)");
        }
        if (grad.contains("t")) g->t = py::float_(grad["t"]);
        readPartial(grad, "q", {nq}, g->q);
        readPartial(grad, "qd", {nq}, g->qd);
        readPartial(grad, "qdd", {nq}, g->qdd);
        readPartial(grad, "tau", {nq}, g->tau);
        readPartial(grad, "wrench", {nw, 6}, g->wrench);
      }
    }
    *value = py::float_(number);
  });
}

std::vector<std::string> wrenchJointsOf(const py::object& cost) {
  py::object names = py::getattr(cost, "wrench_joints", py::list());
  if (PyCallable_Check(names.ptr())) names = names();
  return names.cast<std::vector<std::string>>();
}

int create(const char* params, const pemo_cost_model_info* model, void** out, char* err,
           std::size_t len) noexcept {
  return guarded(err, len, [&] {
    const auto json = nlohmann::json::parse(params ? params : "", nullptr, false);
    if (!json.is_object() || !json.contains("handle") || !json["handle"].is_number_integer())
      throw InputError(
          "parameters must be {handle: N} of a Python cost object; give the object "
          "to pemo.Problem or pemo.solve instead of naming this file");
    const auto it = registry().find(json["handle"].get<long long>());
    if (it == registry().end())
      throw InputError("no Python cost object has handle " + json["handle"].dump());
    auto in = std::make_unique<Instance>();
    in->cost = it->second;
    in->nq = model->nq;
    in->wrenchNames = wrenchJointsOf(in->cost);
    for (const auto& n : in->wrenchNames) in->wrenchNamePtrs.push_back(n.c_str());
    const py::object terminal = py::getattr(in->cost, "terminal", py::none());
    in->hasTerminal = !terminal.is_none() && PyCallable_Check(terminal.ptr());
    *out = in.release();
  });
}

void destroy(void* self) noexcept {
  py::gil_scoped_acquire gil;
  delete static_cast<Instance*>(self);
}

int wrenchJoints(void* self, uint32_t* count, const char* const** names, char* err,
                 std::size_t len) noexcept {
  return guarded(err, len, [&] {
    const auto& in = *static_cast<Instance*>(self);
    *count = static_cast<uint32_t>(in.wrenchNamePtrs.size());
    *names = in.wrenchNamePtrs.data();
  });
}

int running(void* self, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g,
            char* err, std::size_t len) noexcept {
  return evaluate("running", self, s, value, g, err, len);
}

int hasTerminal(void* self, int32_t* out, char* err, std::size_t len) noexcept {
  return guarded(err, len, [&] { *out = static_cast<Instance*>(self)->hasTerminal ? 1 : 0; });
}

int terminal(void* self, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g,
             char* err, std::size_t len) noexcept {
  return evaluate("terminal", self, s, value, g, err, len);
}

}  // namespace

void registerCost(py::module_& m) {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&pemo_cost_plugin_entry), &info) == 0 || !info.dli_fname)
    throw Error(ErrorCategory::Internal, "cannot find the file of the pemo extension module");
  pluginPath() = std::filesystem::absolute(info.dli_fname).string();

  py::class_<PySample>(m, "CostSample", R"doc(
The quantities a cost sees at one sample time (copies; keep them if you like): t [s];
q [rad | m], qd, qdd, tau [N m | N] of shape (N,); wrench of shape (len(wrench_joints), 6),
row k = (fx, fy, fz [N], mx, my, mz [N m]) of wrench_joints[k] in that joint's frame.)doc")
      .def_readonly("t", &PySample::t)
      .def_readonly("q", &PySample::q)
      .def_readonly("qd", &PySample::qd)
      .def_readonly("qdd", &PySample::qdd)
      .def_readonly("tau", &PySample::tau)
      .def_readonly("wrench", &PySample::wrench);

  py::class_<CostHandle>(m, "_CostHandle")
      .def(py::init<py::object>())
      .def_property_readonly("overrides", [](const CostHandle& h) {
        return std::vector<std::string>{"cost.plugin=" + nlohmann::json(pluginPath()).dump(),
                                        "cost.parameters={handle: " + std::to_string(h.id()) + "}"};
      });
}

}  // namespace pemo::python

extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) {
  namespace pp = pemo::python;
  static const pemo_cost_descriptor descriptor = {
      PEMO_COST_ABI_VERSION, static_cast<uint32_t>(sizeof(pemo_cost_descriptor)), "python",
      PEMO_VERSION_TEXT, PEMO_COST_BUILD_FINGERPRINT, &pp::create, &pp::destroy, &pp::wrenchJoints,
      &pp::running, &pp::hasTerminal, &pp::terminal,
      // No second derivatives: the exact Hessian differences the Python cost's gradients. The
      // parameters (a handle) are pemo's own, not declared. No link kinematics.
      nullptr, nullptr, 0, nullptr, nullptr};
  return &descriptor;
}
