// ns per call of the multibody evaluations the optimizer makes per sample, next to Orocos KDL's
// ChainIdSolver_RNE on the same chain in the same run (KDL has no rotors: the paper arm's
// rotors are dropped for KDL, which only makes KDL's job easier).

#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/frame_kinematics.hpp"
#include "pemo/multibody/frame_second_derivatives.hpp"
#include "pemo/multibody/second_derivatives.hpp"
#include "pemo/multibody/urdf.hpp"

namespace {

using namespace pemo::multibody;

struct Case {
  std::string name;
  Model model;
};

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State randomState(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) s.q[i] = u(rng), s.qd[i] = u(rng), s.qdd[i] = u(rng);
  return s;
}

KDL::Frame toKdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

KDL::Chain toKdlChain(const Model& model) {
  KDL::Chain chain;
  for (int j = 0; j < model.nq(); ++j) {
    const Joint& joint = model.joints[j];
    if (joint.parent != j - 1) throw std::runtime_error(model.source + " is not a chain");
    const Eigen::Vector3d a = joint.origin.linear() * joint.axis;
    const KDL::Frame origin = toKdl(joint.origin);
    const KDL::Joint kj(
        joint.name, origin.p, KDL::Vector(a.x(), a.y(), a.z()),
        joint.type == JointType::Revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    const Body& b = joint.body;
    const KDL::RigidBodyInertia inertia(
        b.mass, KDL::Vector(b.com.x(), b.com.y(), b.com.z()),
        KDL::RotationalInertia(b.inertia(0, 0), b.inertia(1, 1), b.inertia(2, 2), b.inertia(0, 1),
                               b.inertia(0, 2), b.inertia(1, 2)));
    chain.addSegment(KDL::Segment(joint.childLink, kj, origin, inertia));
  }
  return chain;
}

// The recursion runs on the kernel path Data picks (AVX2 where the CPU has it); the
// *_portable rows force the portable path in the same run.
void torques(benchmark::State& st, const Model* model, KernelPath path) {
  Data data(*model);
  data.kernel = path;
  const State s = randomState(model->nq());
  for (auto _ : st) {
    computeTorques(*model, data, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(data.tau.data());
  }
}

void torquesAndWrenches(benchmark::State& st, const Model* model, KernelPath path) {
  Data data(*model);
  data.kernel = path;
  const State s = randomState(model->nq());
  for (auto _ : st) {
    computeInverseDynamics(*model, data, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(data.wrench.data());
  }
}

void derivatives(benchmark::State& st, const Model* model) {
  Data data(*model);
  const std::vector<int> first{0};  // tau + the base joint's wrench, as the load costs need
  data.requestWrenchDerivatives(first);
  const State s = randomState(model->nq());
  for (auto _ : st) {
    computeInverseDynamicsDerivatives(*model, data, s.q, s.qd, s.qdd, first);
    benchmark::DoNotOptimize(data.dwrench_dq[0].data());
  }
}

// The Hessian of lambda . tau + mu . W_0 over (q, qd, qdd), the Lagrangian term of the same
// outputs the first-derivative row above differentiates.
void secondDerivatives(benchmark::State& st, const Model* model) {
  Data data(*model);
  SecondDerivativesData second(*model);
  const int n = model->nq();
  const State s = randomState(n);
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(n, 0.5, 1.5);
  const Eigen::VectorXd mu = Eigen::VectorXd::LinSpaced(6, -1.0, 1.0);
  const std::vector<int> first{0};
  for (auto _ : st) {
    computeInverseDynamicsSecondDerivatives(*model, data, second, s.q, s.qd, s.qdd, lambda, first,
                                            mu);
    benchmark::DoNotOptimize(second.hessian.data());
  }
}

// The same Hessian at a constraint's sample: one weighted torque row (the middle joint's), no
// wrench, the contraction the refined samples of a torque-limited solve ask for.
void secondDerivativesOneRow(benchmark::State& st, const Model* model) {
  Data data(*model);
  SecondDerivativesData second(*model);
  const int n = model->nq();
  const State s = randomState(n);
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
  lambda[n / 2] = 1.0;
  const Eigen::VectorXd mu(0);
  for (auto _ : st) {
    computeInverseDynamicsSecondDerivatives(*model, data, second, s.q, s.qd, s.qdd, lambda, {}, mu);
    benchmark::DoNotOptimize(second.hessian.data());
  }
}

void kdlRne(benchmark::State& st, const Model* model) {
  const KDL::Chain chain = toKdlChain(*model);
  const Eigen::Vector3d g = model->gravity;
  KDL::ChainIdSolver_RNE solver(chain, KDL::Vector(g.x(), g.y(), g.z()));
  const State s = randomState(model->nq());
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray q(n), qd(n), qdd(n), tau(n);
  q.data = s.q;
  qd.data = s.qd;
  qdd.data = s.qdd;
  const KDL::Wrenches external(chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (auto _ : st) {
    solver.CartToJnt(q, qd, qdd, external, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}

// The last body's frame, as a tool pose or a workspace row sees it: pose and Jacobian; and
// everything with the q- and qd-derivatives, as a cost on the tool's motion needs.
void frameJacobian(benchmark::State& st, const Model* model) {
  Data data(*model);
  FrameKinematics kin(*model);
  const BodyFrame tool{model->nq() - 1, Eigen::Isometry3d::Identity()};
  const State s = randomState(model->nq());
  for (auto _ : st) {
    computeFrameJacobian(*model, data, tool, s.q, kin);
    benchmark::DoNotOptimize(kin.jacobian.data());
  }
}

void frameDerivatives(benchmark::State& st, const Model* model) {
  Data data(*model);
  FrameKinematics kin(*model);
  const BodyFrame tool{model->nq() - 1, Eigen::Isometry3d::Identity()};
  const State s = randomState(model->nq());
  for (auto _ : st) {
    computeFrameKinematicsDerivatives(*model, data, tool, s.q, s.qd, s.qdd, kin);
    benchmark::DoNotOptimize(kin.dacceleration_dq.data());
  }
}

// The weighted curvature of the tool point's kinematics, sum_r w_r d^2 zeta_r / dy^2 over
// y = (q, qd, qdd), as the exact Hessian of a cost on the tool's motion needs per sample: exact
// (forward mode), and the central differences in q of the weighted first derivatives plus
// one-sided ones in qd (exact there: linear) that it replaces, 3 N + 1 derivative passes.
FrameWeight toolWeight() {
  FrameWeight w;
  w.position = Eigen::Vector3d(0.3, -0.2, 0.1);
  w.rotation = Eigen::Matrix3d::Identity() * 0.5;
  w.velocity = Vector6d::LinSpaced(-1.0, 1.0);
  w.acceleration = Vector6d::LinSpaced(1.0, -0.5);
  return w;
}

void frameSecondDerivatives(benchmark::State& st, const Model* model) {
  Data data(*model);
  FrameKinematics kin(*model);
  FrameSecondDerivatives second(*model);
  const BodyFrame tool{model->nq() - 1, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.1))};
  const State s = randomState(model->nq());
  const FrameWeight w = toolWeight();
  for (auto _ : st) {
    computeFrameJacobian(*model, data, tool, s.q, kin);
    computeFrameSecondDerivatives(*model, kin, s.qd, s.qdd, w, second);
    benchmark::DoNotOptimize(second.hessian.data());
  }
}

void frameSecondDerivativesByDifferences(benchmark::State& st, const Model* model) {
  Data data(*model);
  FrameKinematics kin(*model);
  const int n = model->nq();
  const BodyFrame tool{n - 1, Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.1))};
  const State s = randomState(n);
  const FrameWeight w = toolWeight();
  Eigen::VectorXd y(3 * n), plus(3 * n), minus(3 * n);
  y << s.q, s.qd, s.qdd;
  Eigen::MatrixXd hessian(3 * n, 3 * n);
  const auto weighted = [&](Eigen::VectorXd& g) {
    computeFrameKinematicsDerivatives(*model, data, tool, y.head(n), y.segment(n, n), y.tail(n),
                                      kin);
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d wk = kin.jacobian.col(k).tail<3>();
      double rotation = 0.0;
      for (int b = 0; b < 3; ++b)
        rotation += w.rotation.col(b).dot(wk.cross(kin.pose.linear().col(b)));
      g[k] = w.position.dot(kin.jacobian.col(k).head<3>()) + rotation +
             w.velocity.dot(kin.dvelocity_dq.col(k)) +
             w.acceleration.dot(kin.dacceleration_dq.col(k));
      g[n + k] =
          w.velocity.dot(kin.jacobian.col(k)) + w.acceleration.dot(kin.dacceleration_dqd.col(k));
      g[2 * n + k] = w.acceleration.dot(kin.jacobian.col(k));
    }
  };
  for (auto _ : st) {
    hessian.setZero();
    for (int m = 0; m < n; ++m) {
      const double h = 1e-5 * std::max(1.0, std::abs(y[m])), y0 = y[m];
      y[m] = y0 + h;
      weighted(plus);
      y[m] = y0 - h;
      weighted(minus);
      y[m] = y0;
      hessian.col(m) = (plus - minus) / (2 * h);
    }
    weighted(minus);
    for (int m = n; m < 2 * n; ++m) {
      const double y0 = y[m];
      y[m] = y0 + 1.0;
      weighted(plus);
      y[m] = y0;
      hessian.col(m).segment(n, n) = plus.segment(n, n) - minus.segment(n, n);
    }
    benchmark::DoNotOptimize(hessian.data());
  }
}

void kdlJacobian(benchmark::State& st, const Model* model) {
  const KDL::Chain chain = toKdlChain(*model);
  KDL::ChainJntToJacSolver solver(chain);
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray q(n);
  q.data = randomState(model->nq()).q;
  KDL::Jacobian jac(n);
  for (auto _ : st) {
    solver.JntToJac(q, jac);
    benchmark::DoNotOptimize(jac.data.data());
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const std::string arm = std::string(PEMO_SOURCE_DIR) + "/examples/humanoid_arm/humanoid_arm.urdf";
  if (std::filesystem::exists(arm)) out.push_back({"paper_arm", loadUrdf(arm)});
  const std::string dir = PEMO_ROBOTS_DIR;
  if (!std::filesystem::is_directory(dir)) return out;
  out.push_back({"ur5_robot", loadUrdf(dir + "/ur5_robot.urdf")});
  LoadOptions panda;  // its fingers mimic each other: lock them
  panda.locked = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  out.push_back({"panda", loadUrdf(dir + "/panda.urdf", panda)});
  out.push_back({"talos_left_arm", loadUrdf(dir + "/talos_left_arm.urdf")});
  // The full romeo has arm links whose inertias break the triangle inequality; its trunk and
  // left arm (8 joints) are valid.
  LoadOptions romeo;
  romeo.activeJoints = {"TrunkYaw",  "LShoulderPitch", "LShoulderYaw", "LElbowRoll",
                        "LElbowYaw", "LWristRoll",     "LWristYaw",    "LWristPitch"};
  out.push_back({"romeo_small", loadUrdf(dir + "/romeo_small.urdf", romeo)});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  static const std::vector<Case> all = cases();
  for (const Case& c : all) {
    const Model* m = &c.model;
    const std::string tag = "/" + c.name + "/N=" + std::to_string(m->nq());
    const KernelPath best = Data(*m).kernel;
    benchmark::RegisterBenchmark(("Torques" + tag).c_str(), torques, m, best);
    benchmark::RegisterBenchmark(("TorquesAndWrenches" + tag).c_str(), torquesAndWrenches, m, best);
    if (best != KernelPath::Portable) {
      benchmark::RegisterBenchmark(("Torques_portable" + tag).c_str(), torques, m,
                                   KernelPath::Portable);
      benchmark::RegisterBenchmark(("TorquesAndWrenches_portable" + tag).c_str(),
                                   torquesAndWrenches, m, KernelPath::Portable);
    }
    benchmark::RegisterBenchmark(("Derivatives_TauAndOneWrench" + tag).c_str(), derivatives, m);
    benchmark::RegisterBenchmark(("SecondDerivatives_TauAndOneWrench" + tag).c_str(),
                                 secondDerivatives, m);
    benchmark::RegisterBenchmark(("SecondDerivatives_OneTorqueRow" + tag).c_str(),
                                 secondDerivativesOneRow, m);
    benchmark::RegisterBenchmark(("KDL_ChainIdSolver_RNE" + tag).c_str(), kdlRne, m);
    benchmark::RegisterBenchmark(("FrameJacobian" + tag).c_str(), frameJacobian, m);
    benchmark::RegisterBenchmark(("FrameKinematicsDerivatives" + tag).c_str(), frameDerivatives, m);
    benchmark::RegisterBenchmark(("FrameSecondDerivatives" + tag).c_str(), frameSecondDerivatives,
                                 m);
    benchmark::RegisterBenchmark(("FrameSecondDerivatives_differences" + tag).c_str(),
                                 frameSecondDerivativesByDifferences, m);
    benchmark::RegisterBenchmark(("KDL_ChainJntToJacSolver" + tag).c_str(), kdlJacobian, m);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
