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
#include "pemo/tasks/cost_sdk_links.hpp"
#include "pemo/tasks/cost_sdk_params.hpp"

namespace pemo::sdk {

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
    for (uint32_t l = 0; l < info.n_links; ++l) links_.emplace_back(info.link_names[l]);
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
  /// The model's links, whose kinematics a cost may ask for (Cost::links()).
  const std::vector<std::string>& linkNames() const { return links_; }

 private:
  std::vector<std::string> names_;
  Eigen::Vector3d gravity_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<bool> fixed_;
  std::vector<std::string> links_;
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
using LinkMatrix = Eigen::Matrix<double, PEMO_COST_LINK_SIZE, Eigen::Dynamic>;

/// One sample: t [s]; q, qd, qdd, tau (nq each, SI); wrenches column k = W (f [N], m [N m])
/// of wrenchJoints()[k] in that joint's pre-motion frame; the joint limits in force; links
/// column k the kinematics of links()[k] (named by LinkParts).
struct Sample : LinkParts<Sample> {
  double t;
  Eigen::Map<const Eigen::VectorXd> q, qd, qdd, tau;
  Eigen::Map<const WrenchMatrix> wrenches;
  Limits limits;
  Eigen::Map<const LinkMatrix> links;

  explicit Sample(const pemo_cost_sample& s)
      : t(s.t),
        q(s.q, s.nq),
        qd(s.qd, s.nq),
        qdd(s.qdd, s.nq),
        tau(s.tau, s.nq),
        wrenches(s.wrench, 6, s.n_wrench),
        limits(s.limits, s.nq),
        links(s.link, PEMO_COST_LINK_SIZE, s.n_link) {}
};

/// Partial derivatives of the value with respect to the Sample's entries, same shapes;
/// all zero on entry, so a cost writes only what it depends on.
struct Gradient : LinkParts<Gradient> {
  double& t;
  Eigen::Map<Eigen::VectorXd> q, qd, qdd, tau;
  Eigen::Map<WrenchMatrix> wrenches;
  Eigen::Map<LinkMatrix> links;

  Gradient(pemo_cost_sample_grad& g, uint32_t nq, uint32_t nw, uint32_t nl)
      : t(g.t),
        q(g.q, nq),
        qd(g.qd, nq),
        qdd(g.qdd, nq),
        tau(g.tau, nq),
        wrenches(g.wrench, 6, nw),
        links(g.link, PEMO_COST_LINK_SIZE, nl) {}
};

/// Second derivatives of the value with respect to the Sample's entries z = (t, q, qd, qdd,
/// tau, wrenches column by column, links column by column), all zero on entry; a cost writes
/// the whole symmetric matrix, using the index helpers.
struct Hessian {
  Eigen::Map<Eigen::MatrixXd> matrix;  ///< n_z x n_z, n_z = 1 + 4 nq + 6 n_wrench + 24 n_link
  int nq, nw;

  Hessian(double* data, uint32_t nq_, uint32_t nw_, uint32_t nl)
      : matrix(data, size(nq_, nw_, nl), size(nq_, nw_, nl)),
        nq(static_cast<int>(nq_)),
        nw(static_cast<int>(nw_)) {}
  static int size(uint32_t nq, uint32_t nw, uint32_t nl) {
    return static_cast<int>(1 + 4 * nq + 6 * nw + PEMO_COST_LINK_SIZE * nl);
  }
  static int t() { return 0; }
  int q(int i) const { return 1 + i; }
  int qd(int i) const { return 1 + nq + i; }
  int qdd(int i) const { return 1 + 2 * nq + i; }
  int tau(int i) const { return 1 + 3 * nq + i; }
  /// Component c (0..5) of the wrench column k.
  int wrench(int k, int c) const { return 1 + 4 * nq + 6 * k + c; }
  /// Entry c (PEMO_COST_LINK_* + 0..2) of the link column k.
  int link(int k, int c) const { return 1 + 4 * nq + 6 * nw + PEMO_COST_LINK_SIZE * k + c; }
};

/// A cost J = Phi(final sample) + integral L(sample) dt. A derived class must have a
/// constructor (const Params&, const ModelInfo&); it should validate everything there.
class Cost {
 public:
  virtual ~Cost() = default;
  /// Joints whose wrenches running/terminal read, in the order of Sample::wrenches' columns.
  virtual std::vector<std::string> wrenchJoints() const { return {}; }
  /// Points whose kinematics running/terminal read, in the order of Sample::links' columns.
  virtual std::vector<LinkRequest> links() const { return {}; }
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
  std::vector<LinkRequest> links;
  std::vector<pemo_cost_link> linkRecords;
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
  if (s->n_link != in.links.size())
    throw std::invalid_argument("sample has " + std::to_string(s->n_link) +
                                " links, cost asked for " + std::to_string(in.links.size()));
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
      in->links = in->cost->links();
      for (const auto& l : in->links)
        in->linkRecords.push_back(
            {l.name.c_str(), {l.offset.x(), l.offset.y(), l.offset.z()}, l.key.c_str()});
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
  static int links(void* self, uint32_t* count, const pemo_cost_link** out, char* err,
                   std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      *count = static_cast<uint32_t>(in.linkRecords.size());
      *out = in.linkRecords.data();
    });
  }
  static int running(void* self, const pemo_cost_sample* s, double* value, pemo_cost_sample_grad* g,
                     char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Gradient grad(*g, in.nq, s->n_wrench, s->n_link);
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
      Gradient grad(*g, in.nq, s->n_wrench, s->n_link);
      *value = in.cost->terminal(Sample(*s), grad);
    });
  }
  static int runningHessian(void* self, const pemo_cost_sample* s, double* h, int32_t* supplied,
                            char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Hessian hess(h, in.nq, s->n_wrench, s->n_link);
      *supplied = in.cost->runningHessian(Sample(*s), hess) ? 1 : 0;
    });
  }
  static int terminalHessian(void* self, const pemo_cost_sample* s, double* h, int32_t* supplied,
                             char* err, std::size_t len) noexcept {
    return guarded(err, len, [&] {
      const auto& in = *static_cast<Instance*>(self);
      checkSample(in, s);
      Hessian hess(h, in.nq, s->n_wrench, s->n_link);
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
        ::pemo::sdk::detail::DeclaredParameters<ClassName>::table(),                     \
        &PemoCostAdapter_::links};                                                       \
    return &descriptor;                                                                  \
  }

#endif  // PEMO_TASKS_COST_SDK_HPP
