// A cost with a terminal term, Phi = t_f^2 + sum(q^2), to test the terminal path end to end.
#include <pemo/tasks/cost_sdk.hpp>

namespace {

class TerminalCost : public pemo::sdk::Cost {
 public:
  TerminalCost(const pemo::sdk::Params& params, const pemo::sdk::ModelInfo&) {
    params.rejectUnknown({});
  }
  double running(const pemo::sdk::Sample&, pemo::sdk::Gradient&) const override { return 0.0; }
  bool hasTerminal() const override { return true; }
  double terminal(const pemo::sdk::Sample& s, pemo::sdk::Gradient& g) const override {
    g.t = 2.0 * s.t;
    g.q = 2.0 * s.q;
    return s.t * s.t + s.q.squaredNorm();
  }
};

}  // namespace

PEMO_COST_PLUGIN(TerminalCost, "test_terminal", "0.0.1")
