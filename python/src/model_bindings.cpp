// pemo.Model: a URDF as a multibody model, its joints and limits, and the dynamics (joint
// forces, every joint's reaction wrench, mass matrix, their first derivatives) at one state
// or over a batch of states with the GIL released.

#include <pybind11/stl.h>

#include <numeric>

#include "bindings.hpp"
#include "pemo/core/error.hpp"
#include "pemo/multibody/data.hpp"
#include "pemo/multibody/derivatives.hpp"
#include "pemo/multibody/dynamics.hpp"
#include "pemo/multibody/urdf.hpp"
#include "robot.hpp"

namespace pemo::python {
namespace {

using multibody::Data;
using multibody::Model;

/// The state arguments of one call, checked.
struct State {
  Eigen::Map<const Eigen::VectorXd> q, qd, qdd;
  State(const Robot& r, const Array& q_, const Array& qd_, const Array& qdd_)
      : q(vectorArgument(q_, r.nq(), "q")),
        qd(vectorArgument(qd_, r.nq(), "qd")),
        qdd(vectorArgument(qdd_, r.nq(), "qdd")) {}
};

// Writers of Data's outputs into C-order buffers (per state: tau N, wrench N x 6, M N x N,
// derivative blocks N x N and N x 6 x N).
void copyWrenches(const Data& d, int n, double* out) {
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 6; ++r) out[6 * j + r] = d.wrench[static_cast<std::size_t>(j)](r);
}

void copyMatrix(const Eigen::MatrixXd& m, double* out) {
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out, m.rows(),
                                                                                     m.cols()) = m;
}

void copyWrenchBlocks(const std::vector<multibody::Matrix6Xd>& blocks, int n, double* out) {
  for (int k = 0; k < n; ++k)
    Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(out + 6 * n * k, 6, n) =
        blocks[static_cast<std::size_t>(k)];
}

/// Output arrays of the dynamics, for @p m states (m < 0: one state, no leading axis), with
/// or without the mass matrix.
struct DynamicsOut {
  Array tau, wrench, mass;
  bool withMass;
  DynamicsOut(py::ssize_t m, int n, bool withMassMatrix) : withMass(withMassMatrix) {
    tau = m < 0 ? newArray({n}) : newArray({m, n});
    wrench = m < 0 ? newArray({n, 6}) : newArray({m, n, 6});
    if (withMass) mass = m < 0 ? newArray({n, n}) : newArray({m, n, n});
  }
  void write(const Data& d, int n, py::ssize_t i) {
    std::copy(d.tau.data(), d.tau.data() + n, tau.mutable_data() + i * n);
    copyWrenches(d, n, wrench.mutable_data() + i * 6 * n);
    if (withMass) copyMatrix(d.massMatrix, mass.mutable_data() + i * n * n);
  }
  py::dict dict() const {
    py::dict out;
    out["tau"] = tau;
    out["wrench"] = wrench;
    if (withMass) out["mass_matrix"] = mass;
    return out;
  }
};

struct DerivativesOut {
  Array tau, wrench, dtau[3], dwrench[3];
  DerivativesOut(py::ssize_t m, int n) {
    tau = m < 0 ? newArray({n}) : newArray({m, n});
    wrench = m < 0 ? newArray({n, 6}) : newArray({m, n, 6});
    for (int k = 0; k < 3; ++k) {
      dtau[k] = m < 0 ? newArray({n, n}) : newArray({m, n, n});
      dwrench[k] = m < 0 ? newArray({n, 6, n}) : newArray({m, n, 6, n});
    }
  }
  void write(const Data& d, int n, py::ssize_t i) {
    std::copy(d.tau.data(), d.tau.data() + n, tau.mutable_data() + i * n);
    copyWrenches(d, n, wrench.mutable_data() + i * 6 * n);
    const Eigen::MatrixXd* dt[3] = {&d.dtau_dq, &d.dtau_dqd, &d.dtau_dqdd};
    const std::vector<multibody::Matrix6Xd>* dw[3] = {&d.dwrench_dq, &d.dwrench_dqd,
                                                      &d.dwrench_dqdd};
    for (int k = 0; k < 3; ++k) {
      copyMatrix(*dt[k], dtau[k].mutable_data() + i * n * n);
      copyWrenchBlocks(*dw[k], n, dwrench[k].mutable_data() + i * 6 * n * n);
    }
  }
  py::dict dict() const {
    static const char* names[3] = {"q", "qd", "qdd"};
    py::dict out;
    out["tau"] = tau;
    out["wrench"] = wrench;
    for (int k = 0; k < 3; ++k) {
      out[("dtau_d" + std::string(names[k])).c_str()] = dtau[k];
      out[("dwrench_d" + std::string(names[k])).c_str()] = dwrench[k];
    }
    return out;
  }
};

/// Runs @p evaluate on every row of the (M x N) state arrays with the GIL released, on one
/// workspace of its own, writing into the outputs makeOut(M) returns.
template <class MakeOut, class Evaluate>
py::dict batch(const Robot& r, const Array& q, const Array& qd, const Array& qdd, MakeOut makeOut,
               Evaluate evaluate) {
  const int n = r.nq();
  checkMatrixArgument(q, n, "q");
  checkMatrixArgument(qd, n, "qd");
  checkMatrixArgument(qdd, n, "qdd");
  const py::ssize_t m = q.shape(0);
  if (qd.shape(0) != m || qdd.shape(0) != m)
    throw InputError("q, qd, qdd: expected the same number of states (rows), got " +
                     std::to_string(m) + ", " + std::to_string(qd.shape(0)) + ", " +
                     std::to_string(qdd.shape(0)));
  auto out = makeOut(m);
  {
    py::gil_scoped_release release;
    Data data(*r.model);
    data.requestWrenchDerivatives(r.allJoints);
    for (py::ssize_t i = 0; i < m; ++i) {
      using Row = Eigen::Map<const Eigen::VectorXd>;
      evaluate(data, Row(q.data() + i * n, n), Row(qd.data() + i * n, n),
               Row(qdd.data() + i * n, n));
      out.write(data, n, i);
    }
  }
  return out.dict();
}

Robot fromUrdf(const std::string& path, std::optional<std::vector<std::string>> active,
               std::optional<std::map<std::string, double>> locked, std::optional<Array> gravity,
               bool requireLimits) {
  multibody::LoadOptions options;
  if (active) options.activeJoints = *active;
  if (locked) options.locked = *locked;
  if (gravity) options.gravity = Eigen::Vector3d(vectorArgument(*gravity, 3, "gravity"));
  options.requireLimits = requireLimits;
  return Robot(multibody::loadUrdf(path, options));
}

py::dict limits(const Model& model) {
  const int n = model.nq();
  Array lower = newArray({n}), upper = newArray({n}), velocity = newArray({n}),
        effort = newArray({n});
  for (int j = 0; j < n; ++j) {
    const auto& l = model.joints[static_cast<std::size_t>(j)].limits;
    lower.mutable_data()[j] = l.lower;
    upper.mutable_data()[j] = l.upper;
    velocity.mutable_data()[j] = l.velocity;
    effort.mutable_data()[j] = l.effort;
  }
  py::dict out;
  out["lower"] = lower;
  out["upper"] = upper;
  out["velocity"] = velocity;
  out["effort"] = effort;
  return out;
}

void evalDynamics(const Model& model, Data& d, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd,
                  const Eigen::Ref<const Eigen::VectorXd>& qdd, bool withMass) {
  multibody::computeInverseDynamics(model, d, q, qd, qdd);
  if (withMass) multibody::computeMassMatrix(model, d, q);
}

}  // namespace

Robot::Robot(Model m)
    : model(std::make_shared<const Model>(std::move(m))), data(std::make_unique<Data>(*model)) {
  allJoints.resize(static_cast<std::size_t>(model->nq()));
  std::iota(allJoints.begin(), allJoints.end(), 0);
  data->requestWrenchDerivatives(allJoints);
}

void registerModel(py::module_& m) {
  py::class_<Robot>(m, "Model", R"doc(
A robot arm in subsystem form, loaded from URDF; immutable.

Joint order is the URDF tree's depth-first order (see joint_names). Units are SI throughout:
q [rad | m], qd [rad/s | m/s], qdd [rad/s^2 | m/s^2], tau [N m | N], wrench rows
(fx, fy, fz [N], mx, my, mz [N m]) of what a joint's parent exerts on the subtree below it,
moment about the joint origin, in the joint's frame before it moves.)doc")
      .def_static("from_urdf", &fromUrdf, py::arg("path"), py::kw_only(),
                  py::arg("active") = py::none(), py::arg("locked") = py::none(),
                  py::arg("gravity") = py::none(), py::arg("require_limits") = false,
                  R"doc(
Loads the URDF at `path`.

active: joint names that stay movable (default: every movable joint not locked);
locked: {joint: value [rad | m]} held fixed; gravity: 3 numbers [m/s^2] in the root frame
(default (0, 0, -9.81)); require_limits: demand effort > 0 and velocity > 0 on every active
joint, as optimizing does. Raises pemo.InputError / pemo.ModelError with the loader's message.)doc")
      .def_property_readonly("nq", &Robot::nq, "Number of joints (generalized coordinates).")
      .def_property_readonly(
          "joint_names", [](const Robot& r) { return r.model->jointNames(); },
          "Joint names in model order.")
      .def_property_readonly(
          "limits", [](const Robot& r) { return limits(*r.model); },
          "URDF limits as arrays in joint order: lower, upper [rad | m], velocity "
          "[rad/s | m/s], effort [N m | N]; absent ones are +-inf.")
      .def_property_readonly(
          "gravity",
          [](const Robot& r) {
            Array g = newArray({3});
            std::copy(r.model->gravity.data(), r.model->gravity.data() + 3, g.mutable_data());
            return g;
          },
          "Gravity [m/s^2] in the root link frame.")
      .def_property_readonly(
          "locked", [](const Robot& r) { return r.model->locked; },
          "Joints held fixed and their values [rad | m].")
      .def_property_readonly(
          "source", [](const Robot& r) { return r.model->source; }, "The URDF file.")
      .def(
          "torques",
          [](Robot& r, const Array& q, const Array& qd, const Array& qdd) {
            const State s(r, q, qd, qdd);
            multibody::computeTorques(*r.model, *r.data, s.q, s.qd, s.qdd);
            Array tau = newArray({r.nq()});
            std::copy(r.data->tau.data(), r.data->tau.data() + r.nq(), tau.mutable_data());
            return tau;
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "Joint forces tau [N m | N] (shape (N,)) at one state, rotor terms included.")
      .def(
          "mass_matrix",
          [](Robot& r, const Array& q) {
            multibody::computeMassMatrix(*r.model, *r.data, vectorArgument(q, r.nq(), "q"));
            Array out = newArray({r.nq(), r.nq()});
            copyMatrix(r.data->massMatrix, out.mutable_data());
            return out;
          },
          py::arg("q"), "Joint-space mass matrix M(q) (N, N), rotors included.")
      .def(
          "dynamics",
          [](Robot& r, const Array& q, const Array& qd, const Array& qdd, bool withMass) {
            const State s(r, q, qd, qdd);
            evalDynamics(*r.model, *r.data, s.q, s.qd, s.qdd, withMass);
            DynamicsOut out(-1, r.nq(), withMass);
            out.write(*r.data, r.nq(), 0);
            return out.dict();
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("mass_matrix") = true,
          R"doc(
Inverse dynamics at one state (arrays of shape (N,)), what `pemo dynamics` prints:
{"tau": (N,) [N m | N], "wrench": (N, 6) row j = W of joint j, "mass_matrix": (N, N)}
(left out when mass_matrix=False).)doc")
      .def(
          "derivatives",
          [](Robot& r, const Array& q, const Array& qd, const Array& qdd) {
            const State s(r, q, qd, qdd);
            multibody::computeInverseDynamicsDerivatives(*r.model, *r.data, s.q, s.qd, s.qdd,
                                                         r.allJoints);
            DerivativesOut out(-1, r.nq());
            out.write(*r.data, r.nq(), 0);
            return out.dict();
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), R"doc(
Exact first derivatives at one state: "tau" (N,), "wrench" (N, 6), "dtau_dq", "dtau_dqd",
"dtau_dqdd" (N, N; row i = d tau_i, dtau_dqdd = M) and "dwrench_dq", "dwrench_dqd",
"dwrench_dqdd" (N, 6, N; [j, r, c] = d W_j[r] / d x_c).)doc")
      .def(
          "dynamics_batch",
          [](const Robot& r, const Array& q, const Array& qd, const Array& qdd, bool withMass) {
            const Model& model = *r.model;
            return batch(
                r, q, qd, qdd, [&](py::ssize_t m) { return DynamicsOut(m, r.nq(), withMass); },
                [&](Data& d, auto q_, auto qd_, auto qdd_) {
                  evalDynamics(model, d, q_, qd_, qdd_, withMass);
                });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"), py::kw_only(), py::arg("mass_matrix") = true,
          R"doc(
dynamics() over M states: q, qd, qdd of shape (M, N); results with a leading axis M
("tau" (M, N), "wrench" (M, N, 6), "mass_matrix" (M, N, N)). Runs without the GIL.)doc")
      .def(
          "derivatives_batch",
          [](const Robot& r, const Array& q, const Array& qd, const Array& qdd) {
            const Model& model = *r.model;
            const auto& joints = r.allJoints;
            return batch(
                r, q, qd, qdd, [&](py::ssize_t m) { return DerivativesOut(m, r.nq()); },
                [&](Data& d, auto q_, auto qd_, auto qdd_) {
                  multibody::computeInverseDynamicsDerivatives(model, d, q_, qd_, qdd_, joints);
                });
          },
          py::arg("q"), py::arg("qd"), py::arg("qdd"),
          "derivatives() over M states (arrays (M, N)); every result gains a leading axis M. "
          "Runs without the GIL.")
      .def("__repr__", [](const Robot& r) {
        return "<pemo.Model " + r.model->source + ": " + std::to_string(r.nq()) + " joints>";
      });
}

}  // namespace pemo::python
