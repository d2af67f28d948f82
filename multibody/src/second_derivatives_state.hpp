#pragma once
// State of the second-derivative sweeps (second_derivatives_kernel.inc): dual numbers carrying
// K directional derivatives at once, 3-vectors and spatial vectors over any scalar, and the
// per-joint nodes. Plain data, shared by both kernel paths; their arithmetic is in dual.inc.

#include <vector>

#include "pemo/multibody/data.hpp"

namespace pemo::multibody::detail {

/// Directions one sweep differentiates along.
constexpr int kDirections = 4;

/// K derivatives as one GCC/Clang vector, so that each operation on them is one SIMD
/// instruction (or two) instead of K scalar ones the compiler does not always vectorize.
template <int K>
struct TangentOf;
template <>
struct TangentOf<4> {
  typedef double type __attribute__((vector_size(32)));
};

// alignas: without AVX enabled GCC aligns a 32-byte vector to 16 only, and both kernel paths
// must agree on the layout (the AVX2 one moves it with aligned instructions).
template <int K>
struct alignas(32) Dual {
  double v;                       ///< value
  typename TangentOf<K>::type d;  ///< derivative along each of the K directions
};
using D = Dual<kDirections>;

/// K values of a quantity that is linear and homogeneous in the seeded inputs: with input i
/// seeded as the unit vector of lane i, lane i holds the quantity's derivative along input i,
/// exactly (a linear map's columns), without a value part to carry. dual.inc defines no
/// product of two Tangents, so a computation that is not linear in them does not compile.
template <int K>
struct alignas(32) Tangent {
  typename TangentOf<K>::type d;
};
using DT = Tangent<kDirections>;

template <class T>
struct Vec3 {
  T e[3];
  const T& operator[](int i) const { return e[i]; }
};

/// Spatial vector (linear, angular) at the root origin.
template <class T>
struct Six {
  Vec3<T> l, a;
};

template <class G>
struct Inertia {
  double m;
  Vec3<G> h, theta[3];  // first moment, rotational inertia about the root origin (columns)
};
template <class M>
struct VelocityProduct {
  Vec3<M> beta, b22[3];  // [0 beta~; -beta~ B22], as in derivatives_kernel.inc
};

/// A node per joint: its body subtree and, in the projections, its own rotor.
template <class G, class M>
struct Node {
  Vec3<G> R[3], t, axis;  // link pose (rotation columns, origin), joint axis
  Six<G> S, nu, A, Ybar;  // A: sum of lambda_a S_a + nu_a over a at or above this joint
  Inertia<G> I;           // of the body, then of the body subtree with its rotors
  VelocityProduct<M> B;
  Six<M> v, a, cv, ca, F, H, Zbar;
  Vec3<M> u, moment;  // rotor: w_parent x axis, its force (a pure moment)
  M spin;             // rotor: axial angular momentum
};

struct SecondOrderWorkspace {
  std::vector<Node<D, D>> qNodes;
  std::vector<Node<double, DT>> qdNodes;
  std::vector<D> q, qd, g;            // seeded inputs, differentiated gradient
  std::vector<DT> qdLinear, gLinear;  // the same for the qd sweeps
  std::vector<Vector6d> mu;           // wrench weights per joint
  std::vector<char> requested;        // joint has a weighted wrench
  // Which weighted terms can reach a joint: a weight or wrench above it makes its L non-zero,
  // one in its subtree its Ybar and Zbar. Where neither can, the terms they multiply are
  // exactly zero and the sweeps skip them (a constraint's sample weights one torque row).
  std::vector<char> weightAbove;  // L_j != 0 possible
  std::vector<char> weightBelow;  // Ybar_j, Zbar_j != 0 possible (after j's own weight)
};

}  // namespace pemo::multibody::detail
