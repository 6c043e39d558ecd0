// The four-gyro vertical as rigid bodies, by Kane's method (Kane & Levinson, Dynamics: Theory
// and Applications, 1985, ch. 6): for each coordinate q_j, the sum over the bodies of
//   (m G − m a) · ∂v/∂q'_j − (dL/dt) · ∂ω/∂q'_j   plus the moments' generalized forces   = 0,
// with v, a the velocity and acceleration of a body's centre relative to the non-rotating frame
// through O (O's own acceleration is in G), ω its absolute angular velocity and L its angular
// momentum about its centre.  Every vector is in the track frame F; its time derivatives are
// (d/dt)_F + Ω_f ×, the first taken by a jet along (q', q'', 1).
#include "gyrobench/models/four_gyro_multibody.hpp"

#include "jet.hpp"

#include <cmath>

namespace gyro::multibody {

namespace {

template <class T>
using V = std::array<T, 3>;

template <class T>
V<T> add(const V<T>& a, const V<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
V<T> sub(const V<T>& a, const V<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
V<T> times(const T& k, const V<T>& a) {
  return {k * a[0], k * a[1], k * a[2]};
}
template <class T>
V<T> cross(const V<T>& a, const V<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class T>
T dot(const V<T>& a, const V<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// A rotation by its columns: the images of the body's axes, in F.
template <class T>
struct Rot {
  std::array<V<T>, 3> col;
};
template <class T>
V<T> to_frame(const Rot<T>& R, const V<T>& v) {  // body components -> F
  return add(add(times(v[0], R.col[0]), times(v[1], R.col[1])), times(v[2], R.col[2]));
}
template <class T>
V<T> to_body(const Rot<T>& R, const V<T>& v) {  // F -> body components
  return {dot(R.col[0], v), dot(R.col[1], v), dot(R.col[2], v)};
}
template <class T>
Rot<T> compose(const Rot<T>& A, const Rot<T>& B) {
  return {{to_frame(A, B.col[0]), to_frame(A, B.col[1]), to_frame(A, B.col[2])}};
}
using std::cos;
using std::sin;
template <class T>
Rot<T> rot_x(const T& a) {
  const T c = cos(a), s = sin(a), z{0}, o{1};
  return {{V<T>{o, z, z}, V<T>{z, c, s}, V<T>{z, -s, c}}};
}
template <class T>
Rot<T> rot_y(const T& a) {
  const T c = cos(a), s = sin(a), z{0}, o{1};
  return {{V<T>{c, z, -s}, V<T>{z, o, z}, V<T>{s, z, c}}};
}
template <class T>
Rot<T> rot_z(const T& a) {
  const T c = cos(a), s = sin(a), z{0}, o{1};
  return {{V<T>{c, s, z}, V<T>{-s, c, z}, V<T>{z, z, o}}};
}
template <class T>
V<T> lift(const Vec3& v) {
  return {T{v[0]}, T{v[1]}, T{v[2]}};
}
Vec3 value(const V<Jet>& v) { return {v[0].v, v[1].v, v[2].v}; }
Vec3 rate(const V<Jet>& v) { return {v[0].d, v[1].d, v[2].d}; }

// The units: which coordinate turns each (δ for 1 and 2, γ for 3 and 4) and in which sense, its
// rotor's momentum in its housing's axes (over H), its place on the pendulum (over a), and
// whether its spin axis is the housing's x (units 1, 2) or y (3, 4).
struct Unit {
  int coordinate, sense;
  Vec3 spin, place;
  bool spin_along_x;
};
constexpr int kAlpha = 0, kBeta = 1, kGamma = 2, kDelta = 3;
const std::array<Unit, 4> kUnits = {{{kDelta, +1, {1, 0, 0}, {0, 1, 0}, true},
                                     {kDelta, -1, {-1, 0, 0}, {0, -1, 0}, true},
                                     {kGamma, +1, {0, -1, 0}, {1, 0, 0}, false},
                                     {kGamma, -1, {0, 1, 0}, {-1, 0, 0}, false}}};

Vec3 unit_inertia(const Instrument& m, const Unit& u) {
  const Vec3& J = m.unit_inertia;  // (spin, transverse, axis)
  return u.spin_along_x ? Vec3{J[0], J[1], J[2]} : Vec3{J[1], J[0], J[2]};
}

template <class T>
V<T> frame_rate_t(const Support& s, const T& t) {
  const T psi = s.psi0 + (-s.omega) * t, v = s.v0 + s.v_dot * t;
  const double c = s.U * std::cos(s.phi);
  return {(-c) * sin(psi) + (-1 / s.R) * v, c * cos(psi), T{s.U * std::sin(s.phi) + s.omega}};
}
template <class T>
V<T> field_t(const Support& s, const T& t) {
  const T v = s.v0 + s.v_dot * t;
  return {s.omega * v, T{-s.v_dot}, T{-s.g}};
}

// Every body's place and motion at (q, q', t), in F.
template <class T>
struct Bodies {
  V<T> frame, field;            // Ω_f, G
  Rot<T> pendulum;              // its columns: x', y', z
  V<T> w_pendulum, c_pendulum;  // absolute angular velocity, centre of mass
  V<T> L_pendulum;              // angular momentum about its centre
  std::array<Rot<T>, 4> housing;
  std::array<V<T>, 4> w_unit, c_unit, L_unit;
};

template <class T>
Bodies<T> bodies(const Instrument& m, const Support& s, const std::array<T, 4>& q, const std::array<T, 4>& qd,
                 const T& t) {
  Bodies<T> b;
  b.frame = frame_rate_t(s, t);
  b.field = field_t(s, t);
  b.pendulum = compose(rot_y(q[kAlpha]), rot_x(-q[kBeta]));
  const V<T>& x1 = b.pendulum.col[0];
  const V<T>& z = b.pendulum.col[2];
  // The outer ring turns by α' about η, the pendulum by −β' about x' within it.
  const V<T> eta{T{0}, T{1}, T{0}};
  b.w_pendulum = add(b.frame, sub(times(qd[kAlpha], eta), times(qd[kBeta], x1)));
  b.c_pendulum = times(T{-m.pendulum_cg_depth}, z);
  V<T> body_w = to_body(b.pendulum, b.w_pendulum);
  for (int i = 0; i < 3; ++i) body_w[i] = m.pendulum_inertia[i] * body_w[i];
  b.L_pendulum = to_frame(b.pendulum, body_w);
  for (std::size_t i = 0; i < 4; ++i) {
    const Unit& u = kUnits[i];
    const T theta = static_cast<double>(u.sense) * q[u.coordinate];
    b.housing[i] = compose(b.pendulum, rot_z(theta));
    b.w_unit[i] = add(b.w_pendulum, times(static_cast<double>(u.sense) * qd[u.coordinate], z));
    b.c_unit[i] = to_frame(b.pendulum, lift<T>({m.unit_radius * u.place[0], m.unit_radius * u.place[1], 0.0}));
    const Vec3 J = unit_inertia(m, u);
    V<T> hw = to_body(b.housing[i], b.w_unit[i]);
    for (int k = 0; k < 3; ++k) hw[k] = J[k] * hw[k] + T{m.H * u.spin[k]};
    b.L_unit[i] = to_frame(b.housing[i], hw);
  }
  return b;
}

Bodies<Jet> jet_bodies(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd,
                       const Coordinates& qdd, double t) {
  std::array<Jet, 4> qj, qdj;
  for (int i = 0; i < 4; ++i) {
    qj[i] = {q[i], qd[i], qdd[i]};
    qdj[i] = {qd[i], qdd[i], 0};
  }
  return bodies<Jet>(m, s, qj, qdj, Jet{t, 1, 0});
}

}  // namespace

Vec3 frame_rate(const Support& s, double t) { return frame_rate_t(s, t); }
Vec3 field(const Support& s, double t) { return field_t(s, t); }

Coefficients coefficients(const Instrument& m, double g) {
  // A and B are about axes through O (§2: "about x' and y'"): the pendulum's own about its centre,
  // moved to O by m_P l_P².
  const double shift = m.pendulum_mass * m.pendulum_cg_depth * m.pendulum_cg_depth;
  Coefficients c{m.pendulum_inertia[0] + shift, m.pendulum_inertia[1] + shift, 0, 0,
                 m.pendulum_mass * g * m.pendulum_cg_depth};
  const double ma2 = m.unit_mass * m.unit_radius * m.unit_radius;
  for (const Unit& u : kUnits) {
    const Vec3 J = unit_inertia(m, u);
    // About x' the unit's own inertia J_x, and m a² where it sits off x' (at y' = ±a).
    c.A += J[0] + (u.place[1] != 0 ? ma2 : 0);
    c.B += J[1] + (u.place[0] != 0 ? ma2 : 0);
    (u.coordinate == kDelta ? c.C1 : c.C2) += J[2];
  }
  return c;
}

Kinematics kinematics(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd, double t) {
  const Bodies<double> b = bodies<double>(m, s, q, qd, t);
  Kinematics k;
  for (std::size_t i = 0; i < 4; ++i) {
    k.omega[i] = to_body(b.pendulum, b.w_unit[i]);
    k.H[i] = to_body(b.pendulum, to_frame(b.housing[i], times(m.H, kUnits[i].spin)));
    k.gamma[i] = cross(k.H[i], k.omega[i]);
  }
  Vec3 M = times(m.pendulum_mass, cross(b.c_pendulum, b.field));
  for (const Vec3& c : b.c_unit) M = add(M, times(m.unit_mass, cross(c, b.field)));
  const Vec3 eta{0, 1, 0};
  M = add(M, add(times(-m.S * q[kDelta], eta), times(-m.S * q[kGamma], b.pendulum.col[0])));
  k.external_moment = to_body(b.pendulum, M);
  return k;
}

double jacobi_integral(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd, double t) {
  Instrument still = m;
  still.H = 0;
  const Bodies<double> b = bodies<double>(still, s, q, qd, t);
  const Vec3 wP = b.w_pendulum;
  double T = 0.5 * dot(wP, b.L_pendulum), V = -m.pendulum_mass * dot(b.field, b.c_pendulum);
  const Vec3 vP = cross(wP, b.c_pendulum);
  T += 0.5 * m.pendulum_mass * dot(vP, vP);
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec3 v = cross(wP, b.c_unit[i]);
    T += 0.5 * dot(b.w_unit[i], b.L_unit[i]) + 0.5 * m.unit_mass * dot(v, v);
    V -= m.unit_mass * dot(b.field, b.c_unit[i]);
  }
  V += 0.5 * m.R1 * q[kDelta] * q[kDelta] + 0.5 * m.R2 * q[kGamma] * q[kGamma];
  return T + V;
}

Coordinates equations(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd,
                      const Coordinates& qdd, double t) {
  const Bodies<Jet> b = jet_bodies(m, s, q, qd, qdd, t);
  const Vec3 W = value(b.frame), G = value(b.field), eta{0, 1, 0};
  const Vec3 x1 = value(b.pendulum.col[0]), z = value(b.pendulum.col[2]);
  const Vec3 wP = value(b.w_pendulum);
  // The pendulum's partial angular velocities ∂ω/∂q'_j (the units add their own turn).
  const std::array<Vec3, 4> partial_w = {eta, times(-1.0, x1), Vec3{0, 0, 0}, Vec3{0, 0, 0}};
  // One body's share: its mass and inertia forces against each partial velocity.
  Coordinates E{};
  auto body = [&](double mass, const V<Jet>& c, const V<Jet>& L, const std::array<Vec3, 4>& pw) {
    const Vec3 r = value(c), v = cross(wP, r);
    // a = (d/dt)_F v + Ω_f × v, with (d/dt)_F v = (d/dt)_F ω_P × r + ω_P × (d/dt)_F r.
    const Vec3 a = add(add(cross(rate(b.w_pendulum), r), cross(wP, rate(c))), cross(W, v));
    const Vec3 dL = add(rate(L), cross(W, value(L)));
    const Vec3 force = times(mass, sub(G, a));
    for (int j = 0; j < 4; ++j) E[j] += dot(force, cross(partial_w[j], r)) - dot(dL, pw[j]);
  };
  body(m.pendulum_mass, b.c_pendulum, b.L_pendulum, partial_w);
  for (std::size_t i = 0; i < 4; ++i) {
    std::array<Vec3, 4> pw = partial_w;
    pw[kUnits[i].coordinate] = times(static_cast<double>(kUnits[i].sense), z);
    body(m.unit_mass, b.c_unit[i], b.L_unit[i], pw);
  }
  // The moments' generalized forces: the correction −Sδ on the outer ring about η (its partial
  // angular velocity: η for α), −Sγ x' between the outer ring and the pendulum (the pendulum's
  // partial minus the ring's: −x' for β), the springs between unit 1 (3) and the pendulum (z for
  // δ (γ)).
  E[kAlpha] += -m.S * q[kDelta];
  E[kBeta] += m.S * q[kGamma];
  E[kDelta] += -m.R1 * q[kDelta];
  E[kGamma] += -m.R2 * q[kGamma];
  return E;
}

Coordinates accelerations(const Instrument& m, const Support& s, const Coordinates& q, const Coordinates& qd,
                          double t) {
  const Coordinates e0 = equations(m, s, q, qd, Coordinates{}, t);
  Eigen::Matrix4d M;
  Eigen::Vector4d rhs;
  for (int k = 0; k < 4; ++k) {
    Coordinates unit{};
    unit[k] = 1;
    const Coordinates ek = equations(m, s, q, qd, unit, t);
    for (int j = 0; j < 4; ++j) M(j, k) = ek[j] - e0[j];
    rhs[k] = -e0[k];
  }
  const Eigen::Vector4d a = M.partialPivLu().solve(rhs);
  return {a[0], a[1], a[2], a[3]};
}

Linearization linearize(const Instrument& m, const Support& s, double t) {
  Linearization L;
  const Coordinates zero{};
  const Coordinates e0 = equations(m, s, zero, zero, zero, t);
  for (int j = 0; j < 4; ++j) L.f[j] = e0[j];
  // Central differences at h = 1e-5 rad (and rad/s): the cubic terms leave h² ~ 1e-10 of them.
  const double h = 1e-5;
  for (int k = 0; k < 4; ++k) {
    Coordinates p{}, n{};
    p[k] = h;
    n[k] = -h;
    Coordinates unit{};
    unit[k] = 1;
    const Coordinates acc = equations(m, s, zero, zero, unit, t);  // affine in q'': exact
    const Coordinates qp = equations(m, s, p, zero, zero, t), qn = equations(m, s, n, zero, zero, t);
    const Coordinates vp = equations(m, s, zero, p, zero, t), vn = equations(m, s, zero, n, zero, t);
    for (int j = 0; j < 4; ++j) {
      L.M(j, k) = -(acc[j] - e0[j]);
      L.K(j, k) = -(qp[j] - qn[j]) / (2 * h);
      L.D(j, k) = -(vp[j] - vn[j]) / (2 * h);
    }
  }
  return L;
}

}  // namespace gyro::multibody
