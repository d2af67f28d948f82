// Loader error cases: each failure becomes a pemo::PluginError naming the file or plugin and
// saying what is wrong, and nothing unwinds across the plugin boundary.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pemo/core/error.hpp"
#include "pemo/core/shared_library.hpp"
#include "pemo/tasks/cost_plugin.hpp"

namespace {

using pemo::tasks::CostInstance;
using pemo::tasks::CostLibrary;
using pemo::tasks::CostModelInfo;

std::string badPlugin(const std::string& name) {
  return std::string(PEMO_TEST_BAD_PLUGIN_DIR) + "/pemo_cost_test_" + name + ".so";
}

std::string goodPlugin(const std::string& name) {
  return std::string(PEMO_TEST_PLUGIN_DIR) + "/pemo_cost_" + name + ".so";
}

CostModelInfo twoJoints() {
  CostModelInfo m;
  m.jointNames = {"shoulder", "elbow"};
  m.jointRotation.assign(2, Eigen::Matrix3d::Identity());
  m.jointFrameFixed = {true, false};
  return m;
}

// The message of the PluginError that @p f throws; fails the test if it throws nothing else.
template <class F>
std::string pluginError(F&& f) {
  try {
    f();
  } catch (const pemo::PluginError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no PluginError thrown";
  return "";
}

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(PluginLoader, LoadsAndChecksAGoodPlugin) {
  const auto library = CostLibrary::load(goodPlugin("time_optimal"));
  EXPECT_EQ(library->name(), "time_optimal");
  EXPECT_EQ(library->version(), "1.0.0");
  expectContains(library->buildFingerprint(), "abi=2");
  expectContains(library->label(), goodPlugin("time_optimal"));
}

TEST(PluginLoader, MissingFileIsNamed) {
  const std::string path = badPlugin("does_not_exist");
  const std::string message = pluginError([&] { CostLibrary::load(path); });
  expectContains(message, path);
  expectContains(message, "no such file");
}

TEST(PluginLoader, TextFileIsNotALibrary) {
  const std::string path = badPlugin("not_a_library");
  const std::string message = pluginError([&] { CostLibrary::load(path); });
  expectContains(message, path);
  expectContains(message, "cannot load");
}

TEST(PluginLoader, LibraryWithoutEntryPoint) {
  const std::string message = pluginError([&] { CostLibrary::load(badPlugin("no_entry")); });
  expectContains(message, badPlugin("no_entry"));
  expectContains(message, "no pemo_cost_plugin_entry entry point");
}

TEST(PluginLoader, NullDescriptor) {
  const std::string message = pluginError([&] { CostLibrary::load(badPlugin("null_descriptor")); });
  expectContains(message, "returned no descriptor");
}

TEST(PluginLoader, AbiVersionMismatch) {
  const std::string message = pluginError([&] { CostLibrary::load(badPlugin("abi_version")); });
  expectContains(message, badPlugin("abi_version"));
  expectContains(message, "ABI version " + std::to_string(PEMO_COST_ABI_VERSION + 1) +
                              ", pemo uses " + std::to_string(PEMO_COST_ABI_VERSION));
}

TEST(PluginLoader, StructSizeMismatch) {
  const std::string message = pluginError([&] { CostLibrary::load(badPlugin("struct_size")); });
  expectContains(message, std::to_string(sizeof(pemo_cost_descriptor) + sizeof(void*)) +
                              " bytes, pemo's is " + std::to_string(sizeof(pemo_cost_descriptor)));
}

// A plugin built against the first descriptor layout loads, has no second derivatives, and
// evaluates as before; the bundled ones supply theirs.
TEST(PluginLoader, FirstLayoutLoadsWithoutSecondDerivatives) {
  const auto library = CostLibrary::load(badPlugin("abi_v1"));
  EXPECT_EQ(library->descriptor().struct_size, PEMO_COST_DESCRIPTOR_V1_SIZE);
  EXPECT_EQ(library->runningHessian(), nullptr);
  EXPECT_EQ(library->terminalHessian(), nullptr);
  auto cost = pemo::tasks::CostInstance::create(library, "", twoJoints());
  auto sample = cost->makeSample();
  sample.tau << 1.0, 2.0;
  sample.q[0] = 0.5;
  sample.qd[0] = 2.0;
  auto grad = cost->makeGradient();
  EXPECT_DOUBLE_EQ(cost->running(sample, grad), 5.0 + 1.0);
  Eigen::MatrixXd hess = Eigen::MatrixXd::Constant(1 + 4 * 2, 1 + 4 * 2, 7.0);
  EXPECT_FALSE(cost->secondDerivatives(true, sample, hess));
  EXPECT_EQ(hess, Eigen::MatrixXd::Constant(hess.rows(), hess.cols(), 7.0));
  EXPECT_NE(CostLibrary::load(goodPlugin("joint_load"))->runningHessian(), nullptr);
}

// ABI 1 with the second derivatives appended (the SDK's layout before ABI 2) loads with them,
// and declares no parameters.
TEST(PluginLoader, AbiOneWithSecondDerivativesLoads) {
  const auto library = CostLibrary::load(badPlugin("abi_v1_hessian"));
  EXPECT_EQ(library->abiVersion(), 1u);
  EXPECT_EQ(library->descriptor().struct_size, PEMO_COST_DESCRIPTOR_V1_HESSIAN_SIZE);
  ASSERT_NE(library->runningHessian(), nullptr);
  EXPECT_EQ(library->terminalHessian(), nullptr);
  EXPECT_FALSE(library->declaresParameters());
  auto cost = pemo::tasks::CostInstance::create(library, "", twoJoints());
  auto sample = cost->makeSample();
  sample.tau << 1.0, 2.0;
  Eigen::MatrixXd hess(1 + 4 * 2, 1 + 4 * 2);
  ASSERT_TRUE(cost->secondDerivatives(true, sample, hess));
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(9, 9);
  expected(7, 7) = expected(8, 8) = 2.0;
  EXPECT_EQ(hess, expected);
  EXPECT_TRUE(CostLibrary::load(goodPlugin("joint_load"))->declaresParameters());
}

TEST(PluginLoader, MissingFunctionPointer) {
  const std::string message =
      pluginError([&] { CostLibrary::load(badPlugin("missing_function")); });
  expectContains(message, "'test_missing_function' descriptor lacks a function");
}

TEST(PluginLoader, CreateFailureCarriesThePluginsReason) {
  const auto library = CostLibrary::load(badPlugin("misbehaving"));
  const std::string message =
      pluginError([&] { CostInstance::create(library, R"({"fail": "create"})", twoJoints()); });
  expectContains(message, "cost plugin 'test_misbehaving'");
  expectContains(message, "create failed: asked to fail in create");
}

TEST(PluginLoader, NonStandardExceptionIsCaughtInThePlugin) {
  const auto library = CostLibrary::load(badPlugin("misbehaving"));
  const std::string message = pluginError(
      [&] { CostInstance::create(library, R"({"fail": "create_unknown"})", twoJoints()); });
  expectContains(message, "create failed: unknown exception");
}

TEST(PluginLoader, UnknownParameterIsRejected) {
  const auto library = CostLibrary::load(badPlugin("misbehaving"));
  const std::string message =
      pluginError([&] { CostInstance::create(library, R"({"fial": "x"})", twoJoints()); });
  expectContains(message, "unknown parameter 'fial' (known: fail, after)");
}

TEST(PluginLoader, InvalidParameterJsonIsRejected) {
  const auto library = CostLibrary::load(badPlugin("misbehaving"));
  expectContains(pluginError([&] { CostInstance::create(library, "{fail", twoJoints()); }),
                 "not valid JSON");
  expectContains(pluginError([&] { CostInstance::create(library, "[1, 2]", twoJoints()); }),
                 "must be a mapping");
}

TEST(PluginLoader, ThrowInRunningBecomesPluginError) {
  auto cost = CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                   R"({"fail": "throw"})", twoJoints());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  sample.t = 0.25;
  const std::string message = pluginError([&] { cost->running(sample, grad); });
  expectContains(message, "running failed at t = 0.25 s: asked to throw in running");
}

// The test cost for mid-solve failures: "after" evaluations (passes from t = 0) succeed first.
TEST(PluginLoader, MisbehavingCostFailsAfterTheGivenEvaluations) {
  auto cost = CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                   R"({"fail": "throw", "after": 2})", twoJoints());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  for (const double t : {0.0, 0.5, 1.0, 0.0, 0.5}) {
    sample.t = t;
    EXPECT_EQ(cost->running(sample, grad), t);
    EXPECT_EQ(grad.t, 1.0);
  }
  sample.t = 0.0;
  expectContains(pluginError([&] { cost->running(sample, grad); }),
                 "running failed at t = 0 s: asked to throw in running");
  expectContains(pluginError([&] {
                   CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                        R"({"after": -1})", twoJoints());
                 }),
                 "'after': must be >= 0");
}

TEST(PluginLoader, ThrowInTerminalBecomesPluginError) {
  auto cost = CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                   R"({"fail": "terminal_throw"})", twoJoints());
  ASSERT_TRUE(cost->hasTerminal());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  expectContains(pluginError([&] { cost->terminal(sample, grad); }),
                 "terminal failed at t = 0 s: asked to throw in terminal");
}

TEST(PluginLoader, NonFiniteValueBecomesPluginError) {
  for (const char* mode : {"nan", "inf"}) {
    auto cost = CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                     std::string(R"({"fail": ")") + mode + "\"}", twoJoints());
    auto sample = cost->makeSample();
    auto grad = cost->makeGradient();
    expectContains(pluginError([&] { cost->running(sample, grad); }),
                   std::string("running returned ") + mode);
  }
}

TEST(PluginLoader, NonFiniteGradientBecomesPluginError) {
  auto cost = CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                                   R"({"fail": "nan_gradient"})", twoJoints());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  expectContains(pluginError([&] { cost->running(sample, grad); }),
                 "non-finite derivative with respect to qd[1]");
}

TEST(PluginLoader, UnknownWrenchJointIsRejected) {
  const std::string message = pluginError([&] {
    CostInstance::create(CostLibrary::load(badPlugin("misbehaving")),
                         R"({"fail": "unknown_wrench"})", twoJoints());
  });
  expectContains(message, "wrench of joint 'no_such_joint'");
}

TEST(PluginLoader, WrongSampleSizeIsAnInputError) {
  auto cost = CostInstance::create(CostLibrary::load(goodPlugin("time_optimal")), "", twoJoints());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  sample.qd.resize(3);
  EXPECT_THROW(cost->running(sample, grad), pemo::InputError);
  sample = cost->makeSample();
  grad.tau.resize(1);
  EXPECT_THROW(cost->running(sample, grad), pemo::InputError);
}

TEST(PluginLoader, HostZeroesTheGradientBeforeEachCall) {
  auto cost = CostInstance::create(CostLibrary::load(goodPlugin("time_optimal")), "", twoJoints());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  grad.q.setConstant(5.0);
  grad.t = 3.0;
  EXPECT_EQ(cost->running(sample, grad), 1.0);
  EXPECT_EQ(grad.q.norm(), 0.0);
  EXPECT_EQ(grad.t, 0.0);
}

TEST(PluginLoader, TerminalTermIsEvaluated) {
  auto cost =
      CostInstance::create(CostLibrary::load(badPlugin("terminal_cost")), "{}", twoJoints());
  ASSERT_TRUE(cost->hasTerminal());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  sample.t = 2.0;
  sample.q << 1.0, -3.0;
  EXPECT_DOUBLE_EQ(cost->terminal(sample, grad), 4.0 + 1.0 + 9.0);
  EXPECT_DOUBLE_EQ(grad.t, 4.0);
  EXPECT_DOUBLE_EQ(grad.q[0], 2.0);
  EXPECT_DOUBLE_EQ(grad.q[1], -6.0);
}

TEST(PluginLoader, NoTerminalTermIsZero) {
  auto cost = CostInstance::create(CostLibrary::load(goodPlugin("time_optimal")), "", twoJoints());
  EXPECT_FALSE(cost->hasTerminal());
  auto sample = cost->makeSample();
  auto grad = cost->makeGradient();
  grad.q.setOnes();
  EXPECT_EQ(cost->terminal(sample, grad), 0.0);
  EXPECT_EQ(grad.q.norm(), 0.0);
}

// The instance owns the only remaining reference to its library: dropping the caller's must not
// unload the code the instance still calls, and destroying the instance destroys the object.
TEST(PluginLoader, InstanceKeepsLibraryLoadedAndDestroysItsObject) {
  const std::string path = badPlugin("misbehaving");
  pemo::SharedLibrary probe(path);  // same handle as the loader's (dlopen counts references)
  const auto liveObjects = reinterpret_cast<int (*)()>(probe.symbol("pemo_test_live_objects"));
  const int before = liveObjects();
  {
    auto library = CostLibrary::load(path);
    std::weak_ptr<const CostLibrary> weak = library;
    auto cost = CostInstance::create(library, "{}", twoJoints());
    library.reset();
    EXPECT_FALSE(weak.expired());
    EXPECT_EQ(liveObjects(), before + 1);
    auto sample = cost->makeSample();
    auto grad = cost->makeGradient();
    sample.t = 0.5;
    EXPECT_EQ(cost->running(sample, grad), 0.5);
    cost.reset();
    EXPECT_TRUE(weak.expired());
  }
  EXPECT_EQ(liveObjects(), before);
}

TEST(PluginLoader, SharedLibraryReportsMissingSymbol) {
  pemo::SharedLibrary library(badPlugin("no_entry"));
  EXPECT_EQ(library.find("pemo_cost_plugin_entry"), nullptr);
  EXPECT_NE(library.find("pemo_test_not_an_entry"), nullptr);
  try {
    library.symbol("pemo_cost_plugin_entry");
    FAIL() << "no error";
  } catch (const pemo::PluginError& e) {
    expectContains(e.what(), badPlugin("no_entry") + ": no symbol 'pemo_cost_plugin_entry'");
  }
}

TEST(PluginLoader, LoadCostReportsWhereItSearched) {
  pemo::tasks::PluginSearchPaths paths;
  paths.useEnvironment = false;
  paths.extraDirs = {PEMO_TEST_BAD_PLUGIN_DIR};
  paths.buildTreeDir = "";
  paths.installDirs = std::vector<std::string>{};
  const std::string message =
      pluginError([&] { pemo::tasks::loadCost("nonexistent", paths, "", twoJoints()); });
  expectContains(message, "cost plugin 'nonexistent' not found: no pemo_cost_nonexistent.so in " +
                              std::string(PEMO_TEST_BAD_PLUGIN_DIR));
  auto cost = pemo::tasks::loadCost("test_terminal_cost", paths, "", twoJoints());
  EXPECT_EQ(cost->library().name(), "test_terminal");
}

}  // namespace
