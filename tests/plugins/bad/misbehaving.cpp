// A cost that fails on request (parameter "fail"), to test how the host reports each failure.
// Built with the SDK, so it also tests that the SDK turns exceptions into error texts.
// Parameter "after" (default 0) delays the running failures until that many evaluations have
// succeeded, so a solve can fail mid-way; an evaluation is one pass over the samples, which
// starts at t = 0 (the first call starts one wherever it is). Until then running is L = t.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <pemo/tasks/cost_sdk.hpp>

namespace {

// Counts live objects so a test can see that the host destroys what it created.
int liveObjects = 0;

class Misbehaving : public pemo::sdk::Cost {
 public:
  Misbehaving(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&) {
    params.rejectUnknown({"fail", "after"});
    fail_ = params.string("fail", "");
    after_ = params.integer("after", 0);
    if (after_ < 0) throw pemo::sdk::ParamError("parameter 'after': must be >= 0");
    if (fail_ == "create") throw pemo::sdk::ParamError("asked to fail in create");
    if (fail_ == "create_unknown") throw 42;
    ++liveObjects;
  }
  ~Misbehaving() override { --liveObjects; }

  std::vector<std::string> wrenchJoints() const override {
    if (fail_ == "unknown_wrench") return {"no_such_joint"};
    return {};
  }

  double running(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    if (s.t == 0.0 || passes_ == 0) ++passes_;
    if (passes_ <= after_) return healthy(s, g);
    if (fail_ == "throw") throw std::runtime_error("asked to throw in running");
    if (fail_ == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (fail_ == "inf") return std::numeric_limits<double>::infinity();
    if (fail_ == "nan_gradient") g.qd[s.qd.size() - 1] = std::nan("");
    return healthy(s, g);
  }

  bool hasTerminal() const override { return fail_ == "terminal_throw"; }
  double terminal(const pemo::sdk::Sample&, pemo::sdk::Gradient&) const override {
    throw std::runtime_error("asked to throw in terminal");
  }

 private:
  static double healthy(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) {
    g.t = 1.0;
    return s.t;
  }

  std::string fail_;
  long after_ = 0;
  // running is const for the host; counting evaluations is the whole point of this test cost.
  mutable long passes_ = 0;
};

}  // namespace

// Lets the test read the live-object count through the loaded library.
extern "C" PEMO_COST_EXPORT int pemo_test_live_objects(void) {
  return liveObjects;
}

PEMO_COST_PLUGIN(Misbehaving, "test_misbehaving", "0.0.1")
