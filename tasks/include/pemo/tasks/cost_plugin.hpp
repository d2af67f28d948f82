#pragma once
/// @file
/// Host side of cost plugins: loading and checking a library, creating and calling its cost.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pemo/core/eigen_abi.hpp"
#include "pemo/tasks/cost_abi.h"
#include "pemo/tasks/cost_parameter.hpp"
#include "pemo/tasks/cost_plugin_model.hpp"
#include "pemo/tasks/cost_plugin_search.hpp"

namespace pemo {
class SharedLibrary;
}

namespace pemo::tasks {

/// A loaded cost plugin whose descriptor passed the checks: entry point present, ABI version
/// and descriptor size pemo's (or ABI 1's), name, version and every function present, declared
/// parameters well formed.
class CostLibrary {
 public:
  /// Loads @p path; throws pemo::PluginError naming the file when it is missing, not a
  /// loadable library, has no entry point, or its descriptor does not match.
  static std::shared_ptr<const CostLibrary> load(const std::string& path);
  ~CostLibrary();

  const std::string& path() const;
  const std::string& name() const { return name_; }
  const std::string& version() const { return version_; }
  const std::string& buildFingerprint() const { return fingerprint_; }
  const pemo_cost_descriptor& descriptor() const { return *descriptor_; }
  /// "cost plugin '<name>' (<path>)", the prefix of every message about it.
  std::string label() const;
  /// The optional second-derivative functions, null when the plugin has none (a descriptor of
  /// the first layout, or null pointers).
  using HessianFunction = decltype(pemo_cost_descriptor::running_hessian);
  HessianFunction runningHessian() const { return runningHessian_; }
  HessianFunction terminalHessian() const { return terminalHessian_; }
  /// The function returning the links whose kinematics the cost reads; null when it reads
  /// none (a descriptor of an earlier layout, or a null pointer).
  using LinksFunction = decltype(pemo_cost_descriptor::links);
  LinksFunction links() const { return links_; }
  /// The ABI version the plugin was built for (1 or PEMO_COST_ABI_VERSION).
  uint32_t abiVersion() const { return descriptor_->abi_version; }
  /// True when the plugin declares its parameters (ABI 2); then parameters() lists them.
  bool declaresParameters() const { return declaresParameters_; }
  const std::vector<CostParameter>& parameters() const { return parameters_; }

 private:
  CostLibrary(std::unique_ptr<SharedLibrary> library, const pemo_cost_descriptor* descriptor);

  std::unique_ptr<SharedLibrary> library_;
  const pemo_cost_descriptor* descriptor_;
  std::string name_, version_, fingerprint_;
  HessianFunction runningHessian_ = nullptr;
  HessianFunction terminalHessian_ = nullptr;
  LinksFunction links_ = nullptr;
  bool declaresParameters_ = false;
  std::vector<CostParameter> parameters_;
};

using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;
/// Column k: the kinematics of link request k, laid out as cost_abi.h's PEMO_COST_LINK_*.
using LinkMatrix = Eigen::Matrix<double, PEMO_COST_LINK_SIZE, Eigen::Dynamic>;

/// The quantities at one sample time, host-side storage (make it with
/// CostInstance::makeSample(), then fill it in place).
struct CostSample {
  double t = 0.0;              ///< [s]
  Eigen::VectorXd q, qd, qdd;  ///< nq, [rad | m], [../s], [../s^2]
  Eigen::VectorXd tau;         ///< nq, [N m | N]
  WrenchMatrix wrench;         ///< 6 x wrenchJoints().size(): column k = (f [N], m [N m])
  LinkMatrix link;             ///< 24 x links().size() (pose, velocity, acceleration; SI)
};

/// Partial derivatives of L or Phi with respect to CostSample's entries, same shapes.
struct CostGradient {
  double t = 0.0;
  Eigen::VectorXd q, qd, qdd, tau;
  WrenchMatrix wrench;
  LinkMatrix link;
};

/// A point on a link whose kinematics the cost reads (cost_abi.h's pemo_cost_link).
struct CostLinkRequest {
  std::string name;                                  ///< URDF link
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< [m], link frame
  std::string key;  ///< the cost parameter that named it; empty when none did
};

/// The sample quantities as one vector z = (t, q, qd, qdd, tau, wrench columns, link columns),
/// the order of the cost Hessian: entry m of @p sample (a reference, to perturb it in place)
/// and of @p gradient, and n_z = 1 + 4 nq + 6 wrench columns + 24 link columns.
double& sampleEntry(CostSample& sample, int m);
double gradientEntry(const CostGradient& gradient, int m);
int sampleDimension(const CostSample& sample);

/// A cost object created by a plugin. It keeps its library loaded while it lives. Calls go
/// through a preallocated error buffer: use one instance from one thread at a time.
class CostInstance {
 public:
  /// Creates the cost with parameters @p paramsJson (a JSON object text; empty = none), the
  /// defaults of a declaring plugin's absent parameters filled in.
  /// Throws pemo::PluginError with the plugin's own reason if create fails, or if it asks for
  /// the wrench of a joint the model does not have; pemo::InputError at the request's
  /// parameter (located by @p where when given) if it asks for a link the model does not have.
  static std::unique_ptr<CostInstance> create(std::shared_ptr<const CostLibrary> library,
                                              const std::string& paramsJson,
                                              const CostModelInfo& model,
                                              const ParameterLocations* where = nullptr);
  ~CostInstance();
  CostInstance(const CostInstance&) = delete;
  CostInstance& operator=(const CostInstance&) = delete;

  const CostLibrary& library() const { return *library_; }
  /// Another instance of the same plugin, e.g. for another thread (one instance serves one
  /// thread at a time), created like create() with @p paramsJson for @p model.
  std::unique_ptr<CostInstance> recreate(const std::string& paramsJson,
                                         const CostModelInfo& model) const {
    return create(library_, paramsJson, model);
  }
  int nq() const { return nq_; }
  /// Joints whose wrenches the cost reads, in CostSample::wrench column order.
  const std::vector<std::string>& wrenchJoints() const { return wrenchJoints_; }
  /// Model indices of wrenchJoints().
  const std::vector<int>& wrenchJointIndices() const { return wrenchIndices_; }
  /// Points whose kinematics the cost reads, in CostSample::link column order.
  const std::vector<CostLinkRequest>& links() const { return links_; }
  bool hasTerminal() const { return hasTerminal_; }
  /// The joint limits every sample carries (the model info's, ±inf where it had none).
  const pemo_cost_limits& limits() const { return limits_; }

  /// Zero sample / gradient of the sizes this cost expects.
  CostSample makeSample() const;
  CostGradient makeGradient() const;

  /// L at @p sample; @p grad is overwritten with dL/d(entries). Throws pemo::InputError on
  /// wrong sizes and pemo::PluginError if the plugin fails or returns a non-finite number.
  /// Allocates nothing unless it throws.
  double running(const CostSample& sample, CostGradient& grad);
  /// Phi at the final sample (t = t_f), like running(). Zero (and a zero gradient) if
  /// !hasTerminal().
  double terminal(const CostSample& finalSample, CostGradient& grad);
  /// ∂²L/∂z² (`running`) or ∂²Φ/∂z² into @p hess (n_z square, z as sampleEntry()) when the plugin
  /// supplies them; false (and @p hess untouched) when it does not. Throws like running().
  /// Allocates nothing unless it throws.
  bool secondDerivatives(bool running, const CostSample& sample, Eigen::MatrixXd& hess);

 private:
  CostInstance(std::shared_ptr<const CostLibrary> library, void* object, int nq);
  using Function = decltype(pemo_cost_descriptor::running);
  void resetGradient(CostGradient& grad) const;
  double evaluate(Function function, const char* what, const CostSample& sample,
                  CostGradient& grad);
  void checkSample(const CostSample& sample) const;
  pemo_cost_sample view(const CostSample& sample) const;
  void setLimits(const CostModelInfo& model);
  void setLinks(const CostModelInfo& model, const ParameterLocations* where);

  std::shared_ptr<const CostLibrary> library_;
  void* object_;
  int nq_;
  std::vector<std::string> wrenchJoints_;
  std::vector<int> wrenchIndices_;
  std::vector<CostLinkRequest> links_;
  bool hasTerminal_ = false;
  Eigen::VectorXd positionLower_, positionUpper_, velocity_, effort_;
  pemo_cost_limits limits_{};
  std::array<char, 1024> error_{};
};

/// The file findCostPlugin() finds for @p nameOrPath; throws pemo::PluginError listing the
/// folders searched when there is none.
std::string findCostPluginOrThrow(const std::string& nameOrPath, const PluginSearchPaths& paths);

/// Finds (findCostPlugin), loads and creates the cost @p nameOrPath; throws pemo::PluginError
/// listing the folders searched when a bare name is not found.
std::unique_ptr<CostInstance> loadCost(const std::string& nameOrPath,
                                       const PluginSearchPaths& paths,
                                       const std::string& paramsJson, const CostModelInfo& model);

}  // namespace pemo::tasks
