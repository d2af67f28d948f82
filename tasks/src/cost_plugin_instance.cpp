#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "pemo/core/error.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks {
namespace {

std::string formatTime(double t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

void checkSize(const char* what, Eigen::Index actual, Eigen::Index expected) {
  if (actual != expected)
    throw InputError(std::string("cost sample: ") + what + " has " + std::to_string(actual) +
                     " entries, the cost expects " + std::to_string(expected));
}

// Index of the first non-finite of the @p n values at @p v, or -1.
Eigen::Index firstNonFinite(const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return i;
  return -1;
}

}  // namespace

std::unique_ptr<CostInstance> CostInstance::create(std::shared_ptr<const CostLibrary> library,
                                                   const std::string& paramsJson,
                                                   const CostModelInfo& model,
                                                   const ParameterLocations* where) {
  if (!library) throw PluginError("cost plugin: no library given");
  const int nq = model.nq();
  if (static_cast<int>(model.jointRotation.size()) != nq ||
      static_cast<int>(model.jointFrameFixed.size()) != nq)
    throw InputError("cost model info: " + std::to_string(nq) + " joints but " +
                     std::to_string(model.jointRotation.size()) + " rotations and " +
                     std::to_string(model.jointFrameFixed.size()) + " frame flags");
  for (const auto* limit :
       {&model.positionLower, &model.positionUpper, &model.velocity, &model.effort})
    if (limit->size() != 0 && limit->size() != nq)
      throw InputError("cost model info: " + std::to_string(nq) + " joints but " +
                       std::to_string(limit->size()) + " limits of one kind");

  // C views of the model info, alive only for the create call (the plugin copies them).
  std::vector<const char*> names;
  std::vector<double> rotations;
  std::vector<int32_t> fixed;
  for (int j = 0; j < nq; ++j) {
    names.push_back(model.jointNames[j].c_str());
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rotations.push_back(model.jointRotation[j](a, b));
    fixed.push_back(model.jointFrameFixed[j] ? 1 : 0);
  }
  pemo_cost_model_info info{};
  info.nq = static_cast<uint32_t>(nq);
  info.joint_names = names.data();
  for (int a = 0; a < 3; ++a) info.gravity[a] = model.gravity[a];
  info.joint_rotation = rotations.data();
  info.joint_frame_fixed = fixed.data();
  std::vector<const char*> linkNames;
  for (const auto& name : model.linkNames) linkNames.push_back(name.c_str());
  info.n_links = static_cast<uint32_t>(linkNames.size());
  info.link_names = linkNames.data();

  const pemo_cost_descriptor& d = library->descriptor();
  std::array<char, 1024> err{};
  void* object = nullptr;
  const std::string params = library->declaresParameters()
                                 ? withParameterDefaults(library->parameters(), paramsJson)
                                 : paramsJson;
  if (d.create(params.c_str(), &info, &object, err.data(), err.size()) != PEMO_COST_OK)
    throw PluginError(library->label() + ": create failed: " + err.data());
  if (!object) throw PluginError(library->label() + ": create returned no object");
  // From here the instance owns the object, so every later throw destroys it.
  std::unique_ptr<CostInstance> self(new CostInstance(library, object, nq));
  self->setLimits(model);

  uint32_t count = 0;
  const char* const* wrenchNames = nullptr;
  if (d.wrench_joints(object, &count, &wrenchNames, err.data(), err.size()) != PEMO_COST_OK)
    throw PluginError(library->label() + ": wrench_joints failed: " + err.data());
  for (uint32_t k = 0; k < count; ++k) {
    const std::string name = wrenchNames && wrenchNames[k] ? wrenchNames[k] : "";
    int index = -1;
    for (int j = 0; j < nq; ++j)
      if (model.jointNames[j] == name) index = j;
    if (index < 0)
      throw PluginError(library->label() + ": asks for the wrench of joint '" + name +
                        "', which the model does not have");
    self->wrenchJoints_.push_back(name);
    self->wrenchIndices_.push_back(index);
  }

  self->setLinks(model, where);

  int32_t terminal = 0;
  if (d.has_terminal(object, &terminal, err.data(), err.size()) != PEMO_COST_OK)
    throw PluginError(library->label() + ": has_terminal failed: " + err.data());
  self->hasTerminal_ = terminal != 0;
  return self;
}

CostInstance::CostInstance(std::shared_ptr<const CostLibrary> library, void* object, int nq)
    : library_(std::move(library)), object_(object), nq_(nq) {}

void CostInstance::setLimits(const CostModelInfo& model) {
  const double inf = std::numeric_limits<double>::infinity();
  // Absent limits are none at all, as in a URDF without <limit>.
  const auto orNone = [&](const Eigen::VectorXd& v, double none) {
    return v.size() == 0 ? Eigen::VectorXd::Constant(nq_, none) : v;
  };
  positionLower_ = orNone(model.positionLower, -inf);
  positionUpper_ = orNone(model.positionUpper, inf);
  velocity_ = orNone(model.velocity, inf);
  effort_ = orNone(model.effort, inf);
  limits_ = {positionLower_.data(), positionUpper_.data(), velocity_.data(), effort_.data()};
}

void CostInstance::setLinks(const CostModelInfo& model, const ParameterLocations* where) {
  const auto function = library_->links();
  if (!function) return;
  uint32_t count = 0;
  const pemo_cost_link* requests = nullptr;
  if (function(object_, &count, &requests, error_.data(), error_.size()) != PEMO_COST_OK)
    throw PluginError(library_->label() + ": links failed: " + error_.data());
  if (count > 0 && !requests) throw PluginError(library_->label() + ": links returned no list");
  for (uint32_t k = 0; k < count; ++k) {
    const pemo_cost_link& r = requests[k];
    CostLinkRequest link{
        r.name ? r.name : "", {r.offset[0], r.offset[1], r.offset[2]}, r.key ? r.key : ""};
    if (!link.offset.allFinite())
      throw PluginError(library_->label() + ": link '" + link.name + "' has a non-finite offset");
    if (std::find(model.linkNames.begin(), model.linkNames.end(), link.name) ==
        model.linkNames.end()) {
      const std::string at = link.key.empty() ? library_->label() + ": links"
                             : where          ? where->at(link.key)
                                              : "cost.parameters." + link.key;
      std::string known;
      for (const auto& name : model.linkNames) known += (known.empty() ? "" : ", ") + name;
      throw InputError(at + ": unknown link '" + link.name +
                       "' (links: " + (known.empty() ? "none" : known) + ")");
    }
    links_.push_back(std::move(link));
  }
}

CostInstance::~CostInstance() {
  library_->descriptor().destroy(object_);
}

CostSample CostInstance::makeSample() const {
  CostSample s;
  s.q = s.qd = s.qdd = s.tau = Eigen::VectorXd::Zero(nq_);
  s.wrench = WrenchMatrix::Zero(6, static_cast<Eigen::Index>(wrenchJoints_.size()));
  s.link = LinkMatrix::Zero(PEMO_COST_LINK_SIZE, static_cast<Eigen::Index>(links_.size()));
  return s;
}

CostGradient CostInstance::makeGradient() const {
  CostGradient g;
  g.q = g.qd = g.qdd = g.tau = Eigen::VectorXd::Zero(nq_);
  g.wrench = WrenchMatrix::Zero(6, static_cast<Eigen::Index>(wrenchJoints_.size()));
  g.link = LinkMatrix::Zero(PEMO_COST_LINK_SIZE, static_cast<Eigen::Index>(links_.size()));
  return g;
}

double CostInstance::running(const CostSample& sample, CostGradient& grad) {
  return evaluate(library_->descriptor().running, "running", sample, grad);
}

double CostInstance::terminal(const CostSample& finalSample, CostGradient& grad) {
  if (!hasTerminal_) {
    resetGradient(grad);
    return 0.0;
  }
  return evaluate(library_->descriptor().terminal, "terminal", finalSample, grad);
}

void CostInstance::resetGradient(CostGradient& grad) const {
  checkSize("gradient q", grad.q.size(), nq_);
  checkSize("gradient qd", grad.qd.size(), nq_);
  checkSize("gradient qdd", grad.qdd.size(), nq_);
  checkSize("gradient tau", grad.tau.size(), nq_);
  checkSize("gradient wrench columns", grad.wrench.cols(),
            static_cast<Eigen::Index>(wrenchJoints_.size()));
  checkSize("gradient link columns", grad.link.cols(), static_cast<Eigen::Index>(links_.size()));
  grad.t = 0.0;
  grad.q.setZero();
  grad.qd.setZero();
  grad.qdd.setZero();
  grad.tau.setZero();
  grad.wrench.setZero();
  grad.link.setZero();
}

void CostInstance::checkSample(const CostSample& sample) const {
  checkSize("q", sample.q.size(), nq_);
  checkSize("qd", sample.qd.size(), nq_);
  checkSize("qdd", sample.qdd.size(), nq_);
  checkSize("tau", sample.tau.size(), nq_);
  checkSize("wrench columns", sample.wrench.cols(),
            static_cast<Eigen::Index>(wrenchJoints_.size()));
  checkSize("link columns", sample.link.cols(), static_cast<Eigen::Index>(links_.size()));
}

pemo_cost_sample CostInstance::view(const CostSample& sample) const {
  pemo_cost_sample s{};
  s.t = sample.t;
  s.nq = static_cast<uint32_t>(nq_);
  s.q = sample.q.data();
  s.qd = sample.qd.data();
  s.qdd = sample.qdd.data();
  s.tau = sample.tau.data();
  s.n_wrench = static_cast<uint32_t>(wrenchJoints_.size());
  s.wrench = sample.wrench.data();
  s.limits = &limits_;
  s.n_link = static_cast<uint32_t>(links_.size());
  s.link = sample.link.data();
  return s;
}

bool CostInstance::secondDerivatives(bool running, const CostSample& sample,
                                     Eigen::MatrixXd& hess) {
  const auto function = running ? library_->runningHessian() : library_->terminalHessian();
  if (!function || (!running && !hasTerminal_)) return false;
  checkSample(sample);
  const Eigen::Index nz = sampleDimension(sample);
  checkSize("hessian rows", hess.rows(), nz);
  checkSize("hessian columns", hess.cols(), nz);
  hess.setZero();
  const pemo_cost_sample s = view(sample);
  int32_t supplied = 0;
  const char* what = running ? "running_hessian" : "terminal_hessian";
  error_[0] = '\0';
  if (function(object_, &s, hess.data(), &supplied, error_.data(), error_.size()) != PEMO_COST_OK)
    throw PluginError(library_->label() + ": " + what + " failed at t = " + formatTime(sample.t) +
                      " s: " + error_.data());
  if (supplied == 0) return false;
  const Eigen::Index bad = firstNonFinite(hess.data(), hess.size());
  if (bad >= 0)
    throw PluginError(library_->label() + ": " + what + " returned a non-finite entry " +
                      std::to_string(bad) + " at t = " + formatTime(sample.t) + " s");
  return true;
}

double CostInstance::evaluate(Function function, const char* what, const CostSample& sample,
                              CostGradient& grad) {
  checkSample(sample);
  resetGradient(grad);

  const pemo_cost_sample s = view(sample);

  pemo_cost_sample_grad g{};
  g.q = grad.q.data();
  g.qd = grad.qd.data();
  g.qdd = grad.qdd.data();
  g.tau = grad.tau.data();
  g.wrench = grad.wrench.data();
  g.link = grad.link.data();

  double value = 0.0;
  error_[0] = '\0';
  if (function(object_, &s, &value, &g, error_.data(), error_.size()) != PEMO_COST_OK)
    throw PluginError(library_->label() + ": " + what + " failed at t = " + formatTime(sample.t) +
                      " s: " + error_.data());
  grad.t = g.t;
  if (!std::isfinite(value))
    throw PluginError(library_->label() + ": " + what + " returned " + formatTime(value) +
                      " at t = " + formatTime(sample.t) + " s");
  struct Part {
    const char* name;
    const double* data;
    Eigen::Index size;
  };
  const Part parts[] = {{"t", &grad.t, 1},
                        {"q", grad.q.data(), grad.q.size()},
                        {"qd", grad.qd.data(), grad.qd.size()},
                        {"qdd", grad.qdd.data(), grad.qdd.size()},
                        {"tau", grad.tau.data(), grad.tau.size()},
                        {"wrench", grad.wrench.data(), grad.wrench.size()},
                        {"link", grad.link.data(), grad.link.size()}};
  for (const Part& part : parts) {
    const Eigen::Index bad = firstNonFinite(part.data, part.size);
    if (bad >= 0)
      throw PluginError(library_->label() + ": " + what + " returned a non-finite derivative " +
                        "with respect to " + part.name + "[" + std::to_string(bad) +
                        "] at t = " + formatTime(sample.t) + " s");
  }
  return value;
}

std::string findCostPluginOrThrow(const std::string& nameOrPath, const PluginSearchPaths& paths) {
  const auto file = findCostPlugin(nameOrPath, paths);
  if (file) return *file;
  std::string searched;
  for (const auto& dir : costPluginSearchDirs(paths))
    searched += (searched.empty() ? "" : ", ") + dir;
  throw PluginError("cost plugin '" + nameOrPath + "' not found: no " +
                    costPluginFileName(nameOrPath) + " in " +
                    (searched.empty() ? std::string("any search folder") : searched) +
                    " (add a folder with --plugin-path or PEMO_PLUGIN_PATH)");
}

std::unique_ptr<CostInstance> loadCost(const std::string& nameOrPath,
                                       const PluginSearchPaths& paths,
                                       const std::string& paramsJson, const CostModelInfo& model) {
  return CostInstance::create(CostLibrary::load(findCostPluginOrThrow(nameOrPath, paths)),
                              paramsJson, model);
}

}  // namespace pemo::tasks
