#include <cstddef>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/core/shared_library.hpp"
#include "pemo/tasks/cost_parameter.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace pemo::tasks {
namespace {

// The first two fields are the only ones whose place every ABI version keeps, so they are read
// before trusting anything else the descriptor holds.
struct DescriptorHead {
  uint32_t abi_version;
  uint32_t struct_size;
};
static_assert(offsetof(pemo_cost_descriptor, abi_version) == offsetof(DescriptorHead, abi_version));
static_assert(offsetof(pemo_cost_descriptor, struct_size) == offsetof(DescriptorHead, struct_size));

// ABI 1 descriptors end before the declared parameters, with or without the second
// derivatives before them; ABI 2 ones are pemo's own, or end before the link kinematics.
bool knownLayout(uint32_t abi, uint32_t size) {
  if (abi == 1)
    return size == PEMO_COST_DESCRIPTOR_V1_SIZE || size == PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE;
  return abi == PEMO_COST_ABI_VERSION &&
         (size == sizeof(pemo_cost_descriptor) || size == PEMO_COST_DESCRIPTOR_V2_SIZE);
}

void checkDescriptor(const std::string& path, const pemo_cost_descriptor* d) {
  auto fail = [&](const std::string& why) { throw PluginError(path + ": " + why); };
  if (!d) fail(std::string(PEMO_COST_ENTRY_SYMBOL) + "() returned no descriptor");
  const auto* head = reinterpret_cast<const DescriptorHead*>(d);
  if (head->abi_version != 1 && head->abi_version != PEMO_COST_ABI_VERSION)
    fail("cost plugin ABI version " + std::to_string(head->abi_version) + ", pemo uses " +
         std::to_string(PEMO_COST_ABI_VERSION) + " and loads 1" +
         " (rebuild the plugin against this pemo)");
  if (!knownLayout(head->abi_version, head->struct_size))
    fail("cost plugin descriptor is " + std::to_string(head->struct_size) + " bytes, pemo's is " +
         std::to_string(sizeof(pemo_cost_descriptor)) +
         " (ABI 2 without links: " + std::to_string(PEMO_COST_DESCRIPTOR_V2_SIZE) +
         "; ABI 1: " + std::to_string(PEMO_COST_DESCRIPTOR_V1_SIZE) + " or " +
         std::to_string(PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE) +
         "; built against a different cost_abi.h)");
  if (!d->name || d->name[0] == '\0') fail("cost plugin descriptor has no name");
  if (!d->version) fail("cost plugin descriptor has no version");
  if (!d->create || !d->destroy || !d->wrench_joints || !d->running || !d->has_terminal ||
      !d->terminal)
    fail("cost plugin '" + std::string(d->name) + "' descriptor lacks a function");
}

}  // namespace

std::shared_ptr<const CostLibrary> CostLibrary::load(const std::string& path) {
  auto library = std::make_unique<SharedLibrary>(path);
  void* entry = library->find(PEMO_COST_ENTRY_SYMBOL);
  if (!entry)
    throw PluginError(path + ": not a pemo cost plugin (no " PEMO_COST_ENTRY_SYMBOL
                             " entry point)");
  // The entry is C; a C++ plugin that hand-wrote it might still throw, and nothing may unwind
  // out of a load.
  const pemo_cost_descriptor* descriptor = nullptr;
  try {
    descriptor = reinterpret_cast<pemo_cost_entry_fn>(entry)();
  } catch (...) {
    throw PluginError(path + ": " PEMO_COST_ENTRY_SYMBOL "() threw an exception");
  }
  checkDescriptor(path, descriptor);
  return std::shared_ptr<const CostLibrary>(new CostLibrary(std::move(library), descriptor));
}

CostLibrary::CostLibrary(std::unique_ptr<SharedLibrary> library,
                         const pemo_cost_descriptor* descriptor)
    : library_(std::move(library)),
      descriptor_(descriptor),
      name_(descriptor->name),
      version_(descriptor->version),
      fingerprint_(descriptor->build_fingerprint ? descriptor->build_fingerprint : "") {
  // Older layouts end before these: not a byte past a descriptor's struct_size is read.
  if (descriptor->struct_size >= PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE) {
    runningHessian_ = descriptor->running_hessian;
    terminalHessian_ = descriptor->terminal_hessian;
  }
  if (descriptor->abi_version == PEMO_COST_ABI_VERSION && descriptor->parameters) {
    declaresParameters_ = true;
    parameters_ = declaredParameters(label(), descriptor->parameters, descriptor->n_parameters);
  }
  if (descriptor->struct_size == sizeof(pemo_cost_descriptor)) links_ = descriptor->links;
}

CostLibrary::~CostLibrary() = default;

const std::string& CostLibrary::path() const {
  return library_->path();
}

std::string CostLibrary::label() const {
  return "cost plugin '" + name_ + "' (" + path() + ")";
}

}  // namespace pemo::tasks
