// Arithmetic of the forward-mode dual numbers and of the 3-vectors and spatial vectors of
// second_derivatives_state.hpp, written generically over the scalar: double (a constant), Dual
// (a quantity that moves) or a mix, where a double times a Dual costs half a Dual times a Dual.
// second_derivatives_kernel.inc includes it, so it is compiled once per kernel path (its
// functions must not be shared between the paths); no include guard for that reason.

template <int K>
Dual<K> operator+(const Dual<K>& x, const Dual<K>& y) {
  Dual<K> r;
  r.v = x.v + y.v;
  r.d = x.d + y.d;
  return r;
}
template <int K>
Dual<K> operator-(const Dual<K>& x, const Dual<K>& y) {
  Dual<K> r;
  r.v = x.v - y.v;
  r.d = x.d - y.d;
  return r;
}
template <int K>
Dual<K> operator-(const Dual<K>& x) {
  Dual<K> r;
  r.v = -x.v;
  r.d = -x.d;
  return r;
}
template <int K>
Dual<K> operator*(const Dual<K>& x, const Dual<K>& y) {
  Dual<K> r;
  r.v = x.v * y.v;
  r.d = x.v * y.d + x.d * y.v;
  return r;
}
template <int K>
Dual<K> operator*(double s, const Dual<K>& x) {
  Dual<K> r;
  r.v = s * x.v;
  r.d = s * x.d;
  return r;
}
template <int K>
Dual<K> operator*(const Dual<K>& x, double s) {
  return s * x;
}
template <int K>
Dual<K> operator+(const Dual<K>& x, double s) {
  Dual<K> r = x;
  r.v += s;
  return r;
}
template <int K>
Dual<K> operator+(double s, const Dual<K>& x) {
  return x + s;
}
template <int K>
Dual<K> operator-(double s, const Dual<K>& x) {
  return -x + s;
}

/// A Dual that does not move (all derivatives zero).
template <int K>
Dual<K> constantDual(double x) {
  Dual<K> r;
  r.v = x;
  r.d = typename TangentOf<K>::type{};
  return r;
}

template <int K>
Tangent<K> operator+(const Tangent<K>& x, const Tangent<K>& y) {
  return {x.d + y.d};
}
template <int K>
Tangent<K> operator-(const Tangent<K>& x, const Tangent<K>& y) {
  return {x.d - y.d};
}
template <int K>
Tangent<K> operator-(const Tangent<K>& x) {
  return {-x.d};
}
template <int K>
Tangent<K> operator*(double s, const Tangent<K>& x) {
  return {s * x.d};
}
template <int K>
Tangent<K> operator*(const Tangent<K>& x, double s) {
  return {s * x.d};
}

void sinCos(double x, double* s, double* c) {
  detail::sinCos(x, s, c);
}
template <int K>
void sinCos(const Dual<K>& x, Dual<K>* s, Dual<K>* c) {
  double sv, cv;
  detail::sinCos(x.v, &sv, &cv);
  s->v = sv;
  c->v = cv;
  s->d = cv * x.d;
  c->d = -sv * x.d;
}

/// Constants of each scalar: Scalar<T>::constant(x), and zero (the only constant of a
/// Tangent, a homogeneous quantity).
template <class T>
struct Scalar {
  static T constant(double x) { return x; }
  static T zero() { return 0.0; }
};
template <int K>
struct Scalar<Dual<K>> {
  static Dual<K> constant(double x) { return constantDual<K>(x); }
  static Dual<K> zero() { return constantDual<K>(0.0); }
};
template <int K>
struct Scalar<Tangent<K>> {
  static Tangent<K> zero() { return {typename TangentOf<K>::type{}}; }
};

template <class A, class B>
using Sum = decltype(std::declval<const A&>() + std::declval<const B&>());
template <class A, class B>
using Prod = decltype(std::declval<const A&>() * std::declval<const B&>());

/// A padded constant (x, y, z, 0) of Data's joint constants.
Vec3<double> load(const double (&x)[4]) {
  return {{x[0], x[1], x[2]}};
}
template <class T>
Vec3<T> lift(const Vec3<double>& x) {
  return {{Scalar<T>::constant(x[0]), Scalar<T>::constant(x[1]), Scalar<T>::constant(x[2])}};
}
template <class T>
Vec3<T> zero3() {
  return {{Scalar<T>::zero(), Scalar<T>::zero(), Scalar<T>::zero()}};
}
template <class A, class B>
Vec3<Sum<A, B>> operator+(const Vec3<A>& x, const Vec3<B>& y) {
  return {{x[0] + y[0], x[1] + y[1], x[2] + y[2]}};
}
template <class A, class B>
Vec3<Sum<A, B>> operator-(const Vec3<A>& x, const Vec3<B>& y) {
  return {{x[0] - y[0], x[1] - y[1], x[2] - y[2]}};
}
template <class S, class A>
Vec3<Prod<S, A>> operator*(const S& s, const Vec3<A>& x) {
  return {{s * x[0], s * x[1], s * x[2]}};
}
template <class A, class B>
Sum<Prod<A, B>, Prod<A, B>> dot(const Vec3<A>& x, const Vec3<B>& y) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}
template <class A, class B>
Vec3<Sum<Prod<A, B>, Prod<A, B>>> cross(const Vec3<A>& x, const Vec3<B>& y) {
  return {{x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]}};
}
/// The matrix with columns c times x.
template <class A, class B>
auto times(const Vec3<A> (&c)[3], const Vec3<B>& x) {
  return x[0] * c[0] + x[1] * c[1] + x[2] * c[2];
}

/// Rows of the matrix whose columns are c.
template <class T>
void transpose(const Vec3<T> (&c)[3], Vec3<T> (&r)[3]) {
  for (int i = 0; i < 3; ++i) r[i] = {{c[0][i], c[1][i], c[2][i]}};
}

template <class T>
Six<T> six(const Vec3<T>& l, const Vec3<T>& a) {
  return {l, a};
}
template <class T>
Six<T> zero6() {
  return {zero3<T>(), zero3<T>()};
}
template <class A, class B>
Six<Sum<A, B>> operator+(const Six<A>& x, const Six<B>& y) {
  return {x.l + y.l, x.a + y.a};
}
template <class A, class B>
Six<Sum<A, B>> operator-(const Six<A>& x, const Six<B>& y) {
  return {x.l - y.l, x.a - y.a};
}
template <class S, class A>
Six<Prod<S, A>> operator*(const S& s, const Six<A>& x) {
  return {s * x.l, s * x.a};
}
template <class A, class B>
auto dot(const Six<A>& x, const Six<B>& y) {
  return dot(x.l, y.l) + dot(x.a, y.a);
}
/// Motion cross product x × y.
template <class A, class B>
auto crossMotion(const Six<A>& x, const Six<B>& y) {
  return Six<Sum<Prod<A, B>, Prod<A, B>>>{cross(x.a, y.l) + cross(x.l, y.a), cross(x.a, y.a)};
}
/// Force cross product x ×* f = -(x×)^T f.
template <class A, class B>
auto crossForce(const Six<A>& x, const Six<B>& f) {
  return Six<Sum<Prod<A, B>, Prod<A, B>>>{cross(x.a, f.l), cross(x.a, f.a) + cross(x.l, f.l)};
}
