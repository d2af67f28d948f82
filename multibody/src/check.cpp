#include "check.hpp"

#include <pemo/core/error.hpp>

namespace pemo::multibody::detail {

namespace {
std::string modelName(const Model& model) {
  return model.source.empty() ? std::string("model") : model.source;
}
}  // namespace

void checkData(const Model& model, const Data& data, const char* function) {
  if (data.tau.size() != model.nq() || data.sub.size() != model.joints.size()) {
    throw InputError(modelName(model) + ": " + function + ": Data was made for a model with " +
                     std::to_string(data.tau.size()) + " joints, this one has " +
                     std::to_string(model.nq()));
  }
  if (!kernelPathAvailable(data.kernel)) {
    throw InputError(std::string(function) + ": Data asks for the " + toString(data.kernel) +
                     " kernel path, which this build or CPU cannot run");
  }
}

void checkVector(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x, const char* name,
                 const char* function) {
  if (x.size() != model.nq()) {
    throw InputError(modelName(model) + ": " + function + ": '" + name + "' has " +
                     std::to_string(x.size()) + " entries, the model has " +
                     std::to_string(model.nq()) + " joints");
  }
}

}  // namespace pemo::multibody::detail
