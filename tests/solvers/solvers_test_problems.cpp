#include "solvers_test_problems.hpp"

#include <cmath>
#include <limits>

#include <Eigen/LU>

namespace pemo::solvers::test {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double value : values) v[i++] = value;
  return v;
}

}  // namespace

std::vector<SparseEntry> denseStructure(int m, int n) {
  std::vector<SparseEntry> entries;
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < n; ++c) entries.push_back({r, c});
  }
  return entries;
}

// Hock & Schittkowski problem 71, the Ipopt tutorial problem.
KnownProblem hs071() {
  KnownProblem p;
  p.name = "hs071";
  p.hasEqualities = true;
  ProblemSpec& s = p.spec;
  s.n = 4;
  s.m = 2;
  s.xLower = Eigen::VectorXd::Constant(4, 1.0);
  s.xUpper = Eigen::VectorXd::Constant(4, 5.0);
  s.cLower = vec({25.0, 40.0});
  s.cUpper = vec({kInf, 40.0});
  s.x0 = vec({1.0, 5.0, 5.0, 1.0});
  s.jacobian = denseStructure(2, 4);
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    c[0] = x[0] * x[1] * x[2] * x[3];
    c[1] = x.squaredNorm();
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> j) {
    g[0] = x[3] * (2 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1.0;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
    j << x[1] * x[2] * x[3], x[0] * x[2] * x[3], x[0] * x[1] * x[3], x[0] * x[1] * x[2], 2 * x[0],
        2 * x[1], 2 * x[2], 2 * x[3];
  };
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c <= r; ++c) s.hessian.push_back({r, c});
  }
  s.hessianValues = [](const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& l,
                       Eigen::Ref<Eigen::VectorXd> h) {
    // Order (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0) (3,1) (3,2) (3,3).
    h[0] = sigma * 2 * x[3] + l[1] * 2;
    h[1] = sigma * x[3] + l[0] * x[2] * x[3];
    h[2] = l[1] * 2;
    h[3] = sigma * x[3] + l[0] * x[1] * x[3];
    h[4] = l[0] * x[0] * x[3];
    h[5] = l[1] * 2;
    h[6] = sigma * (2 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2];
    h[7] = sigma * x[0] + l[0] * x[0] * x[2];
    h[8] = sigma * x[0] + l[0] * x[0] * x[1];
    h[9] = l[1] * 2;
  };
  p.fStar = 17.0140173;
  p.xStar = vec({1.0, 4.7429994, 3.8211503, 1.3794082});
  return p;
}

// Hock & Schittkowski problem 35: convex quadratic, one linear inequality.
KnownProblem hs035() {
  KnownProblem p;
  p.name = "hs035";
  ProblemSpec& s = p.spec;
  s.n = 3;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Zero(3);
  s.xUpper = Eigen::VectorXd::Constant(3, kInf);
  s.cLower = vec({-kInf});
  s.cUpper = vec({3.0});
  s.x0 = Eigen::VectorXd::Constant(3, 0.5);
  s.jacobian = denseStructure(1, 3);
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = 9 - 8 * x[0] - 6 * x[1] - 4 * x[2] + 2 * x[0] * x[0] + 2 * x[1] * x[1] + x[2] * x[2] +
        2 * x[0] * x[1] + 2 * x[0] * x[2];
    c[0] = x[0] + x[1] + 2 * x[2];
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> j) {
    g[0] = -8 + 4 * x[0] + 2 * x[1] + 2 * x[2];
    g[1] = -6 + 4 * x[1] + 2 * x[0];
    g[2] = -4 + 2 * x[2] + 2 * x[0];
    j << 1, 1, 2;
  };
  p.fStar = 1.0 / 9.0;
  p.xStar = vec({4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0});
  return p;
}

// Rosenbrock's function restricted to the unit disk; the constraint is active at the optimum.
// Reference: the 1-D minimum along the circle x = (cos t, sin t), found by bisection.
KnownProblem rosenbrockDisk() {
  KnownProblem p;
  p.name = "rosenbrock_disk";
  ProblemSpec& s = p.spec;
  s.n = 2;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(2, -1.5);
  s.xUpper = Eigen::VectorXd::Constant(2, 1.5);
  s.cLower = vec({-kInf});
  s.cUpper = vec({1.0});
  s.x0 = Eigen::VectorXd::Zero(2);
  s.jacobian = denseStructure(1, 2);
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = std::pow(1 - x[0], 2) + 100 * std::pow(x[1] - x[0] * x[0], 2);
    c[0] = x.squaredNorm();
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> j) {
    g[0] = -2 * (1 - x[0]) - 400 * x[0] * (x[1] - x[0] * x[0]);
    g[1] = 200 * (x[1] - x[0] * x[0]);
    j << 2 * x[0], 2 * x[1];
  };
  p.fStar = 0.0456748087;
  p.xStar = vec({0.7864151542, 0.6176983125});
  return p;
}

// min |A x - b|^2 subject to C x = d; the reference solves the KKT system directly.
KnownProblem equalityLeastSquares() {
  Eigen::MatrixXd A(6, 4);
  A << 1, 2, 0, -1,  //
      0, 1, 3, 1,    //
      2, -1, 1, 0,   //
      1, 1, 1, 1,    //
      -1, 0, 2, 3,   //
      0, 2, -1, 1;
  const Eigen::VectorXd b = vec({1, -2, 3, 0.5, 2, -1});
  Eigen::MatrixXd C(2, 4);
  C << 1, 1, 1, 1,  //
      1, -1, 2, 0;
  const Eigen::VectorXd d = vec({1.0, 0.5});

  KnownProblem p;
  p.name = "equality_least_squares";
  p.hasEqualities = true;
  ProblemSpec& s = p.spec;
  s.n = 4;
  s.m = 2;
  s.xLower = Eigen::VectorXd::Constant(4, -kInf);
  s.xUpper = Eigen::VectorXd::Constant(4, kInf);
  s.cLower = d;
  s.cUpper = d;
  s.x0 = Eigen::VectorXd::Zero(4);
  s.jacobian = denseStructure(2, 4);
  s.values = [A, b, C](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = (A * x - b).squaredNorm();
    c = C * x;
  };
  s.derivatives = [A, b, C](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                            Eigen::Ref<Eigen::VectorXd> j) {
    g = 2 * A.transpose() * (A * x - b);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 4; ++c) j[r * 4 + c] = C(r, c);
    }
  };
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6);
  K.topLeftCorner(4, 4) = 2 * A.transpose() * A;
  K.topRightCorner(4, 2) = C.transpose();
  K.bottomLeftCorner(2, 4) = C;
  Eigen::VectorXd rhs(6);
  rhs << 2 * A.transpose() * b, d;
  p.xStar = K.fullPivLu().solve(rhs).head(4);
  p.fStar = (A * p.xStar - b).squaredNorm();
  return p;
}

// Like the trajectory problem: few variables, many two-sided rows. The rows bound x in a regular
// 400-gon of inradius 1 (|a_k . x| <= 1, a_k at angles pi k / 200); (2, 2) lies on the normal of
// the facet at pi/4, so its projection is (1, 1)/sqrt(2).
KnownProblem manyInequalities() {
  constexpr int kRows = 200;
  KnownProblem p;
  p.name = "many_inequalities";
  ProblemSpec& s = p.spec;
  s.n = 2;
  s.m = kRows;
  s.xLower = Eigen::VectorXd::Constant(2, -10.0);
  s.xUpper = Eigen::VectorXd::Constant(2, 10.0);
  s.cLower = Eigen::VectorXd::Constant(kRows, -1.0);
  s.cUpper = Eigen::VectorXd::Constant(kRows, 1.0);
  s.x0 = Eigen::VectorXd::Zero(2);
  s.jacobian = denseStructure(kRows, 2);
  Eigen::MatrixXd normals(kRows, 2);
  for (int k = 0; k < kRows; ++k) {
    const double angle = M_PI * k / kRows;
    normals(k, 0) = std::cos(angle);
    normals(k, 1) = std::sin(angle);
  }
  s.values = [normals](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = (x - Eigen::Vector2d(2, 2)).squaredNorm();
    c = normals * x;
  };
  s.derivatives = [normals](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                            Eigen::Ref<Eigen::VectorXd> j) {
    g = 2 * (x - Eigen::Vector2d(2, 2));
    for (int k = 0; k < kRows; ++k) {
      j[2 * k] = normals(k, 0);
      j[2 * k + 1] = normals(k, 1);
    }
  };
  p.xStar = Eigen::Vector2d::Constant(1.0 / std::sqrt(2.0));
  p.fStar = 2 * std::pow(2 - 1.0 / std::sqrt(2.0), 2);
  return p;
}

// A row bounded on both sides whose LOWER side is active: (0.3, 0.2) lies inside the hole of the
// annulus 1 <= |x|^2 <= 4, so the nearest feasible point is its projection onto the unit circle.
// The start lies beyond the ring's middle (|x|^2 = 3.24 > 2.5), so a backend that folds the two
// sides into one row must switch sides on the way.
KnownProblem annulus() {
  const Eigen::Vector2d target(0.3, 0.2);
  KnownProblem p;
  p.name = "annulus_lower_side";
  ProblemSpec& s = p.spec;
  s.n = 2;
  s.m = 1;
  s.xLower = Eigen::VectorXd::Constant(2, -kInf);
  s.xUpper = Eigen::VectorXd::Constant(2, kInf);
  s.cLower = vec({1.0});
  s.cUpper = vec({4.0});
  s.x0 = vec({0.0, 1.8});
  s.jacobian = denseStructure(1, 2);
  s.values = [target](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = (x - target).squaredNorm();
    c[0] = x.squaredNorm();
  };
  s.derivatives = [target](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                           Eigen::Ref<Eigen::VectorXd> j) {
    g = 2 * (x - target);
    j = 2 * x;
  };
  s.hessian = {{0, 0}, {1, 1}};
  s.hessianValues = [](const Eigen::VectorXd&, double objFactor, const Eigen::VectorXd& lambda,
                       Eigen::Ref<Eigen::VectorXd> h) {
    h.setConstant(2 * objFactor + 2 * lambda[0]);
  };
  p.xStar = target.normalized();
  p.fStar = std::pow(1.0 - target.norm(), 2);
  return p;
}

ProblemSpec infeasible() {
  ProblemSpec s;
  s.n = 2;
  s.m = 2;
  s.xLower = Eigen::VectorXd::Constant(2, -5.0);
  s.xUpper = Eigen::VectorXd::Constant(2, 5.0);
  s.cLower = vec({-kInf, 3.0});
  s.cUpper = vec({1.0, kInf});
  s.x0 = Eigen::VectorXd::Zero(2);
  s.jacobian = denseStructure(2, 2);
  s.values = [](const Eigen::VectorXd& x, double& f, Eigen::Ref<Eigen::VectorXd> c) {
    f = x[0] * x[0] + 2 * x[1] * x[1];
    c[0] = x.squaredNorm();
    c[1] = x[0] + x[1];
  };
  s.derivatives = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g,
                     Eigen::Ref<Eigen::VectorXd> j) {
    g << 2 * x[0], 4 * x[1];
    j << 2 * x[0], 2 * x[1], 1, 1;
  };
  return s;
}

ProblemSpec boxedSpec(int n, int m, double lower, double upper) {
  ProblemSpec s;
  s.n = n;
  s.m = m;
  s.xLower = Eigen::VectorXd::Constant(n, lower);
  s.xUpper = Eigen::VectorXd::Constant(n, upper);
  return s;
}

std::vector<KnownProblem> knownProblems() {
  return {hs071(),  hs035(), rosenbrockDisk(), equalityLeastSquares(), manyInequalities(),
          annulus()};
}

}  // namespace pemo::solvers::test
