/// @file
/// Header-only C++ SDK for writing pemo cost plugins.
///
/// A plugin derives from pemo::sdk::Cost, reads its parameters in its constructor and exports
/// itself with PEMO_COST_PLUGIN. Everything here compiles into the plugin; pemo only sees the C
/// ABI of cost_abi.h, so exceptions thrown by the class become error texts, never unwinding
/// into pemo.
///
/// @code
/// class MinEffort : public pemo::sdk::Cost {
///  public:
///   static constexpr std::array parameters{pemo::sdk::Parameter{
///       "weight", PEMO_COST_PARAM_NUMBER, "1.0", "factor of the squared torques [1/(N m)^2]"}};
///   MinEffort(const pemo::sdk::Params& p, const pemo::sdk::ModelInfo&)
///       : weight_(p.number("weight")) {}
///   double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
///     g.tau = 2.0 * weight_ * s.tau;
///     return weight_ * s.tau.squaredNorm();
///   }
///  private:
///   double weight_;
/// };
/// PEMO_COST_PLUGIN(MinEffort, "min_effort", "1.0.0")
/// @endcode
///
/// A class that declares `parameters` (a std::array of Parameter, empty for none) has them
/// checked by pemo against the problem file, with defaults filled in, and listed by
/// `pemo plugins --json`; one without checks its own (Params::rejectUnknown).
#ifndef PEMO_TASKS_COST_SDK_HPP
#define PEMO_TASKS_COST_SDK_HPP

#include <Eigen/Core>
#include <array>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "pemo/tasks/cost_abi.h"

namespace pemo::sdk {

/// Thrown (inside the plugin) for a bad parameter or a request the model cannot satisfy;
/// its message reaches the user as the reason create failed.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read-only view of the cost parameters (a JSON object from the problem file).
/// Getters without a fallback make the key required.
class Params {
 public:
  /// @param json JSON object text; an empty text or "null" means no parameters.
  explicit Params(const char* json) {
    const std::string text = json ? json : "";
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      json_ = nlohmann::json::object();
      return;
    }
    try {
      json_ = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw ParamError(std::string("parameters are not valid JSON: ") + e.what());
    }
    if (json_.is_null()) json_ = nlohmann::json::object();
    if (!json_.is_object()) throw ParamError("parameters must be a mapping of names to values");
  }

  bool has(const std::string& key) const { return json_.contains(key); }
  const nlohmann::json& json() const { return json_; }

  double number(const std::string& key) const { return toNumber(key, required(key)); }
  double number(const std::string& key, double fallback) const {
    return has(key) ? toNumber(key, json_.at(key)) : fallback;
  }

  long integer(const std::string& key) const { return toInteger(key, required(key)); }
  long integer(const std::string& key, long fallback) const {
    return has(key) ? toInteger(key, json_.at(key)) : fallback;
  }

  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_boolean()) throw ParamError("parameter '" + key + "': expected true or false");
    return v.get<bool>();
  }

  std::string string(const std::string& key) const { return toString(key, required(key)); }
  std::string string(const std::string& key, const std::string& fallback) const {
    return has(key) ? toString(key, json_.at(key)) : fallback;
  }

  /// A list of numbers; @p size > 0 demands exactly that many.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              std::size_t size = 0) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_array()) throw ParamError("parameter '" + key + "': expected a list of numbers");
    if (size > 0 && v.size() != size)
      throw ParamError("parameter '" + key + "': expected " + std::to_string(size) +
                       " numbers, got " + std::to_string(v.size()));
    std::vector<double> out;
    out.reserve(v.size());
    for (const auto& e : v) out.push_back(toNumber(key, e));
    return out;
  }

  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& fallback) const {
    if (!has(key)) return fallback;
    const auto& v = json_.at(key);
    if (!v.is_array()) throw ParamError("parameter '" + key + "': expected a list of strings");
    std::vector<std::string> out;
    for (const auto& e : v) out.push_back(toString(key, e));
    return out;
  }

  /// Throws ParamError naming the first key not in @p known, so typos in a problem file are
  /// reported instead of silently falling back to a default.
  void rejectUnknown(std::initializer_list<const char*> known) const { rejectUnknownIn(known); }
  /// rejectUnknown() for any range of names (const char*).
  template <class Names>
  void rejectUnknownIn(const Names& known) const {
    for (const auto& item : json_.items()) {
      bool found = false;
      for (const char* k : known) found = found || item.key() == k;
      if (found) continue;
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      throw ParamError("unknown parameter '" + item.key() +
                       "' (known: " + (list.empty() ? std::string("none") : list) + ")");
    }
  }

 private:
  const nlohmann::json& required(const std::string& key) const {
    if (!has(key)) throw ParamError("missing parameter '" + key + "'");
    return json_.at(key);
  }
  static double toNumber(const std::string& key, const nlohmann::json& v) {
    if (!v.is_number()) throw ParamError("parameter '" + key + "': expected a number");
    return v.get<double>();
  }
  static long toInteger(const std::string& key, const nlohmann::json& v) {
    if (!v.is_number_integer()) throw ParamError("parameter '" + key + "': expected an integer");
    return v.get<long>();
  }
  static std::string toString(const std::string& key, const nlohmann::json& v) {
    if (!v.is_string()) throw ParamError("parameter '" + key + "': expected a string");
    return v.get<std::string>();
  }

  nlohmann::json json_;
};

/// The model as a cost sees it (copied at create; owned by the cost's side of the ABI).
class ModelInfo {
 public:
  explicit ModelInfo(const pemo_cost_model_info& info)
      : gravity_(info.gravity[0], info.gravity[1], info.gravity[2]) {
    for (uint32_t j = 0; j < info.nq; ++j) {
      names_.emplace_back(info.joint_names[j]);
      Eigen::Matrix3d r;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) r(a, b) = info.joint_rotation[9 * j + 3 * a + b];
      rotations_.push_back(r);
      fixed_.push_back(info.joint_frame_fixed[j] != 0);
    }
  }

  int nq() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& jointNames() const { return names_; }
  /// Index of joint @p name; ParamError listing the joints if there is none.
  int jointIndex(const std::string& name) const {
    for (std::size_t j = 0; j < names_.size(); ++j)
      if (names_[j] == name) return static_cast<int>(j);
    std::string list;
    for (const auto& n : names_) list += (list.empty() ? "" : ", ") + n;
    throw ParamError("unknown joint '" + name + "' (joints: " + list + ")");
  }
  /// Gravity [m/s^2] in the root frame.
  const Eigen::Vector3d& gravity() const { return gravity_; }
  /// Rotation of joint @p j's pre-motion frame in the root frame (at q = 0 unless fixed).
  const Eigen::Matrix3d& jointRotation(int j) const { return rotations_.at(j); }
  /// True if joint @p j's pre-motion frame does not move (its parent is the fixed root).
  bool jointFrameFixed(int j) const { return fixed_.at(j); }

 private:
  std::vector<std::string> names_;
  Eigen::Vector3d gravity_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<bool> fixed_;
};

/// A declared parameter: name, type (PEMO_COST_PARAM_*), default as JSON text (nullptr:
/// required; "null": the cost derives it) and a one-line doc with the unit.
using Parameter = pemo_cost_parameter;

/// The joint limits in force for the problem (URDF after the problem file's `limits:`), nq
/// each, ±inf where a joint has none.
struct Limits {
  Eigen::Map<const Eigen::VectorXd> positionLower, positionUpper;  ///< [rad | m]
  Eigen::Map<const Eigen::VectorXd> velocity;                      ///< [rad/s | m/s]
  Eigen::Map<const Eigen::VectorXd> effort;                        ///< [N m | N]

  Limits(const pemo_cost_limits* l, uint32_t nq)
      : positionLower(checked(l)->position_lower, nq),
        positionUpper(l->position_upper, nq),
        velocity(l->velocity, nq),
        effort(l->effort, nq) {}

 private:
  static const pemo_cost_limits* checked(const pemo_cost_limits* l) {
    if (!l) throw std::invalid_argument("sample without joint limits");
    return l;
  }
};

using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One sample: t [s]; q, qd, qdd, tau (nq each, SI); wrenches column k = W (f [N], m [N m])
/// of wrenchJoints()[k] in that joint's pre-motion frame; the joint limits in force.
struct Sample {
  double t;
  Eigen::Map<const Eigen::VectorXd> q, qd, qdd, tau;
  Eigen::Map<const WrenchMatrix> wrenches;
  Limits limits;

  explicit Sample(const pemo_cost_sample& s)
      : t(s.t),
        q(s.q, s.nq),
        qd(s.qd, s.nq),
        qdd(s.qdd, s.nq),
        tau(s.tau, s.nq),
        wrenches(s.wrench, 6, s.n_wrench),
        limits(s.limits, s.nq) {}
};

/// Partial derivatives of the value with respect to the Sample's entries, same shapes;
/// all zero on entry, so a cost writes only what it depends on.
struct Gradient {
  double& t;
  Eigen::Map<Eigen::VectorXd> q, qd, qdd, tau;
  Eigen::Map<WrenchMatrix> wrenches;

  Gradient(pemo_cost_sample_grad& g, uint32_t nq, uint32_t nw)
      : t(g.t),
        q(g.q, nq),
        qd(g.qd, nq),
        qdd(g.qdd, nq),
        tau(g.tau, nq),
        wrenches(g.wrench, 6, nw) {}
};

/// Second derivatives of the value with respect to the Sample's entries z = (t, q, qd, qdd,
/// tau, wrenches column by column), all zero on entry; a cost writes the whole symmetric
/// matrix, using the index helpers.
struct Hessian {
  Eigen::Map<Eigen::MatrixXd> matrix;  ///< n_z x n_z, n_z = 1 + 4 nq + 6 n_wrench
  int nq;

  Hessian(double* data, uint32_t nq_, uint32_t nw)
      : matrix(data, 1 + 4 * nq_ + 6 * nw, 1 + 4 * nq_ + 6 * nw), nq(static_cast<int>(nq_)) {}
  static int t() { return 0; }
  int q(int i) const { return 1 + i; }
  int qd(int i) const { return 1 + nq + i; }
  int qdd(int i) const { return 1 + 2 * nq + i; }
  int tau(int i) const { return 1 + 3 * nq + i; }
  /// Component c (0..5) of the wrench column k.
  int wrench(int k, int c) const { return 1 + 4 * nq + 6 * k + c; }
};

/// A cost J = Phi(final sample) + integral L(sample) dt. A derived class must have a
/// constructor (const Params&, const ModelInfo&); it should validate everything there.
class Cost {
 public:
  virtual ~Cost() = default;
  /// Joints whose wrenches running/terminal read, in the order of Sample::wrenches' columns.
  virtual std::vector<std::string> wrenchJoints() const { return {}; }
  /// L at a sample; writes dL/d(entries) into @p grad.
  virtual double running(const Sample& sample, Gradient& grad) const = 0;
  virtual bool hasTerminal() const { return false; }
  /// Phi at the final sample (t = t_f); writes dPhi/d(entries) into @p grad.
  virtual double terminal(const Sample& /*final*/, Gradient& /*grad*/) const { return 0.0; }
  /// Optional: d²L/dz² into @p hess; false (the default) when the cost has none, and pemo then
  /// differentiates the gradient.
  virtual bool runningHessian(const Sample& /*sample*/, Hessian& /*hess*/) const { return false; }
  /// Optional: d²Phi/dz², like runningHessian().
  virtual bool terminalHessian(const Sample& /*final*/, Hessian& /*hess*/) const { return false; }
};

namespace detail {

inline void writeError(char* err, std::size_t len, const char* msg) {
  if (!err || len == 0) return;
  std::size_t n = 0;
  for (; msg[n] != '\0' && n + 1 < len; ++n)
    err[n] = (msg[n] == '\n' || msg[n] == '\r') ? ' ' : msg[n];
  err[n] = '\0';
}

/// Runs @p f, turning any exception into an error status and text: nothing may unwind
/// through the C boundary.
template <class F>
int guarded(char* err, std::size_t len, F&& f) noexcept {
  try {
    f();
    return PEMO_COST_OK;
  } catch (const std::exception& e) {
    writeError(err, len, e.what());
  } catch (...) {
    writeError(err, len, "unknown exception");
  }
  return PEMO_COST_ERROR;
}

/// What create hands back as the opaque object: the cost and the data the ABI lends out.
struct Instance {
  std::unique_ptr<Cost> cost;
  uint32_t nq = 0;
  std::vector<std::string> wrenchNames;
  std::vector<const char*> wrenchNamePtrs;
};

inline void checkSample(const Instance& in, const pemo_cost_sample* s) {
  if (!s) throw std::invalid_argument("null sample");
  if (s->nq != in.nq)
    throw std::invalid_argument("sample has " + std::to_string(s->nq) + " joints, model has " +
                                std::to_string(in.nq));
  if (s->n_wrench != in.wrenchNames.size())
    throw std::invalid_argument("sample has " + std::to_string(s->n_wrench) +
                                " wrenches, cost asked for " +
                                std::to_string(in.wrenchNames.size()));
}

// The class's `parameters` array, if it declares one.
template <class C, class = void>
struct DeclaredParameters {
  static constexpr uint32_t count = 0;
  static const Parameter* table() { return nullptr; }
  static void rejectUndeclared(const Params&) {}
};
template <class C>
struct DeclaredParameters<C, std::void_t<decltype(C::parameters)>> {
  static constexpr uint32_t count = static_cast<uint32_t>(C::parameters.size());
  // A declaration of none still needs a pointer: null means "declares nothing".
  static const Parameter* table() {
    static const Parameter none{};
    return count == 0 ? &none : C::parameters.data();
  }
  // pemo checks the problem file before create; this covers a host that calls create directly.
  static void rejectUndeclared(const Params& params) {
    std::array<const char*, C::parameters.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = C::parameters[i].name;
    params.rejectUnknownIn(names);
  }
};

template <class C>
struct Adapter {
  static_assert(std::is_base_of<Cost, C>::value,
                "PEMO_COST_PLUGIN: class must derive from pemo::sdk::Cost");
  static_assert(std::is_constructible<C, const Params&, const ModelInfo&>::value,
                "PEMO_COST_PLUGIN: class needs a constructor (const Params&, const ModelInfo&)");

  static int create(const char* params, const pemo_cost_model_info* model, void** out, char* err,
                    std::size_t len) noexcept {
    return guarded(err, len, [&] {
      if (!model || !out) throw std::invalid_argument("null model info or output");
      *out = nullptr;
      auto in = std::make_unique<Instance>();
      const Params checked(params);
      DeclaredParameters<C>::rejectUndeclared(checked);
      in->cost = std::make_unique<C>(checked, ModelInfo(*model));
      in->nq = model->nq;
      in->wrenchNames = in->cost->wrenchJoints();
      for (const auto& n : in->wrenchNames) in->wrenchNamePtrs.push_back(n.c_str());
      *out = in.release();
    });
  }
  static void destroy(void* self) noexcept { delete static_cast<Instance*>(self); }
  static int wrenchJoints(void* self, uint32_t* count, const char* const** names, char* err,
                          std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      *count = static_cast<uint32_t>(in.wrenchNamePtrs.size());
      *names = in.wrenchNamePtrs.data();
    });
  }
  static int running(void* self, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g,
                     char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Gradient grad(*g, in.nq, s->n_wrench);
      *value = in.cost->running(Sample(*s), grad);
    });
  }
  static int hasTerminal(void* self, int32_t* out, char* err, std::size_t len) noexcept {
    return guarded(err, len,
                   [&] { *out = static_cast<Instance*>(self)->cost->hasTerminal() ? 1 : 0; });
  }
  static int terminal(void* self, const pemo_cost_sample* s, double* value,
                      pemo_cost_sample_grad* g, char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Gradient grad(*g, in.nq, s->n_wrench);
      *value = in.cost->terminal(Sample(*s), grad);
    });
  }
  static int runningHessian(void* self, const pemo_cost_sample* s, double* h, int32_t* supplied,
                            char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Hessian hess(h, in.nq, s->n_wrench);
      *supplied = in.cost->runningHessian(Sample(*s), hess) ? 1 : 0;
    });
  }
  static int terminalHessian(void* self, const pemo_cost_sample* s, double* h, int32_t* supplied,
                             char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Hessian hess(h, in.nq, s->n_wrench);
      *supplied = in.cost->terminalHessian(Sample(*s), hess) ? 1 : 0;
    });
  }
};

}  // namespace detail
}  // namespace pemo::sdk

/// Exports @p ClassName as the plugin's cost named @p NameLiteral (the file must be
/// pemo_cost_<name>.so for discovery by name; pemo_add_cost_plugin does that). Use once per
/// plugin, at namespace scope.
#define PEMO_COST_PLUGIN(ClassName, NameLiteral, VersionLiteral)                         \
  extern "C" PEMO_COST_EXPORT const pemo_cost_descriptor* pemo_cost_plugin_entry(void) { \
    using PemoCostAdapter_ = ::pemo::sdk::detail::Adapter<ClassName>;                    \
    static const pemo_cost_descriptor descriptor = {                                     \
        PEMO_COST_ABI_VERSION,                                                           \
        static_cast<uint32_t>(sizeof(pemo_cost_descriptor)),                             \
        NameLiteral,                                                                     \
        VersionLiteral,                                                                  \
        PEMO_COST_BUILD_FINGERPRINT,                                                     \
        &PemoCostAdapter_::create,                                                       \
        &PemoCostAdapter_::destroy,                                                      \
        &PemoCostAdapter_::wrenchJoints,                                                 \
        &PemoCostAdapter_::running,                                                      \
        &PemoCostAdapter_::hasTerminal,                                                  \
        &PemoCostAdapter_::terminal,                                                     \
        &PemoCostAdapter_::runningHessian,                                               \
        &PemoCostAdapter_::terminalHessian,                                              \
        ::pemo::sdk::detail::DeclaredParameters<ClassName>::count,                       \
        ::pemo::sdk::detail::DeclaredParameters<ClassName>::table()};                    \
    return &descriptor;                                                                  \
  }

#endif  // PEMO_TASKS_COST_SDK_HPP
