// Roitenberg (1943) §2 from its first equations: each of (2.1)–(2.11) against what it follows
// from, at random states and inputs, and (2.11) against an independent multibody model of the
// instrument (models/four_gyro_multibody.hpp: rigid bodies, Kane's method, none of the paper's
// equations).  The claims belong to r2-nutation, the case of (2.11).
//
// A step "to first order in the coordinates" leaves a residual of second order: at coordinates
// and rates of size ε the residual falls as ε² (ladder, expected order 2).  The ladders start at
// ε = 1e-4 rad (20″): below U/ω ~ 1e-3 the first-order terms the Earth rate carries (U α) stand
// above the second-order terms the turn carries (ω α²), so a missing first-order term shows.
#include "case_common.hpp"

#include "gyrobench/models/four_gyro_multibody.hpp"

#include <random>

namespace gyro::rcases {

namespace {

namespace mb = multibody;
using mb::Coordinates;
using mb::Vec3;

// The instrument of r2-nutation's parameters.  H = 1 N m s sets the scale (every check is
// relative).  B/2H = C1/2H = C2/2H = mu, as r2-nutation's model; A = 1.25 B, a pendulum whose
// inertias about x' and y' differ, so that a step exchanging them shows.  Each unit's spin,
// transverse and axial inertias are 0.4, 0.3 and 1 times H mu (C1 = two axial ones = 2H mu), at
// a = 0.1 m for mu = 0.5 (a² scaled with mu, so that every inertia scales with mu).  (2.13) as
// corrected by springs-2.13: R1 = R2 = 2Hr.
mb::Instrument instrument(const ParamMap& v, double mu) {
  mb::Instrument m;
  m.H = 1;
  const double Hm = m.H * mu, g = v.at("g");
  m.unit_inertia = {0.4 * Hm, 0.3 * Hm, Hm};
  m.unit_radius = 0.1 * std::sqrt(mu / 0.5);
  m.pendulum_cg_depth = 2 * m.H * v.at("k") / (m.pendulum_mass * g);
  const double shift = m.pendulum_mass * m.pendulum_cg_depth * m.pendulum_cg_depth;
  const double units = 2 * (0.4 + 0.3) * Hm + 2 * m.unit_mass * m.unit_radius * m.unit_radius + shift;
  m.pendulum_inertia = {1.25 * 2 * Hm - units, 2 * Hm - units, 1.5 * Hm};
  m.S = 2 * m.H * v.at("s");
  m.R1 = m.R2 = 2 * m.H * v.at("r");
  return m;
}

// A state and the support's motion: every latitude and course, speeds 5-15 m/s, v' within
// 0.1 m/s², turns within 0.05 rad/s; coordinates within ε and rates within 0.05 ε 1/s (the turn
// rate's size).  The same directions at every ε (one seed): the ladder scales one set of states.
struct Draw {
  mb::Support s;
  Coordinates q, qd;
};

std::vector<Draw> draws(const ParamMap& v, double eps, int n = 32) {
  std::mt19937 gen(20261224u);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Draw> out(static_cast<std::size_t>(n));
  for (Draw& d : out) {
    d.s = {.U = v.at("U"),
           .phi = 1.4 * u(gen),
           .psi0 = std::numbers::pi * u(gen),
           .v0 = 10 + 5 * u(gen),
           .v_dot = 0.1 * u(gen),
           .omega = 0.05 * u(gen),
           .R = v.at("R"),
           .g = v.at("g")};
    for (int i = 0; i < 4; ++i) {
      d.q[i] = eps * u(gen);
      d.qd[i] = 0.05 * eps * u(gen);
    }
  }
  return out;
}

// The printed right-hand sides, at t = 0 (ψ = ψ0, v = v0).  Omega_z = U sin φ + ω.
struct Printed {
  double H, c, sp, cp, vR, Oz;
  Printed(const mb::Support& s, double h)
      : H(h),
        c(s.U * std::cos(s.phi)),
        sp(std::sin(s.psi0)),
        cp(std::cos(s.psi0)),
        vR(s.v0 / s.R),
        Oz(s.U * std::sin(s.phi) + s.omega) {}
  // (2.5): gyro 1's absolute angular velocity in x', y', z.
  Vec3 omega1(const Coordinates& q, const Coordinates& qd) const {
    return {-c * sp - vR - Oz * q[ALPHA] - qd[BETA], c * cp - Oz * q[BETA] + qd[ALPHA], Oz + qd[DELTA]};
  }
  // (2.6)
  Vec3 H1(const Coordinates& q) const { return {H, H * q[DELTA], 0}; }
  // (2.8)
  Vec3 gamma1(const Coordinates& q, const Coordinates& qd) const {
    return {H * q[DELTA] * (Oz + qd[DELTA]), -H * (Oz + qd[DELTA]),
            H * (c * cp + qd[ALPHA]) + H * q[DELTA] * (c * sp + vR + qd[BETA]) - H * Oz * q[BETA]};
  }
  // (2.10): Γx', Γy', Γz1, Γz2.
  std::array<double, 4> gamma(const Coordinates& q, const Coordinates& qd) const {
    return {2 * H * q[DELTA] * Oz - 2 * H * qd[GAMMA], -2 * H * q[GAMMA] * Oz - 2 * H * qd[DELTA],
            2 * H * (c * cp + qd[ALPHA] - Oz * q[BETA]), -2 * H * (c * sp + vR + qd[BETA] + Oz * q[ALPHA])};
  }
};

// (2.3) as (2.11) reads it (the scan's dots misread: lP β, S γ, v'/g; lP α, S δ): M_x', M_y'.
std::array<double, 2> moments_23(const mb::Instrument& m, const mb::Support& s, const Coordinates& q) {
  const double lP = mb::coefficients(m, s.g).lP;
  return {lP * q[BETA] - lP * s.v_dot / s.g - m.S * q[GAMMA],
          -lP * q[ALPHA] - lP * s.v0 * s.omega / s.g - m.S * q[DELTA]};
}

double norm(const double* a, const double* b, int n) {
  double d = 0;
  for (int i = 0; i < n; ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}
double size(const double* a, int n) {
  double d = 0;
  for (int i = 0; i < n; ++i) d += a[i] * a[i];
  return std::sqrt(d);
}

// One step's ladder: the printed expression (`printed`) against the exact one (`exact`), each
// `n` numbers, over the draws at ε: the largest difference and the largest exact size.
template <class F>
LadderRung step_rung(const ParamMap& v, const mb::Instrument& m, double eps, int n, F compare) {
  double e = 0, scale = 0;
  for (const Draw& d : draws(v, eps)) {
    const mb::Kinematics k = mb::kinematics(m, d.s, d.q, d.qd, 0.0);
    std::array<double, 4> printed{}, exact{};
    compare(d, k, printed, exact);
    e = std::max(e, norm(printed.data(), exact.data(), n));
    scale = std::max(scale, size(exact.data(), n));
  }
  return {e, scale};
}

ClaimRecord step_claim(ClaimText text, const char* quantity, double expected_order,
                       std::function<LadderRung(double)> rung) {
  return ladder_claim(std::move(text), {.quantity = quantity,
                                        .interval = "32 random states and supports at each eps (coordinates within "
                                                    "eps, rates within 0.05 eps 1/s)",
                                        .parameter = "eps",
                                        .expected_order = expected_order,
                                        .rungs = halving(1e-4),
                                        .rung = std::move(rung)});
}

// (2.11) as a linear system M q'' + D q' + K q = f in the multibody model's rows (α, β, γ, δ: each
// coordinate's equation), from the instrument's own coefficients.  `alpha_with_B`: the α equation
// carries the inertia about y' (B), which the corrected (2.1) gives it; as printed, A (about x').
mb::Linearization paper_211(const mb::Instrument& m, const mb::Support& s, bool alpha_with_B) {
  const mb::Coefficients c = mb::coefficients(m, s.g);
  const Printed p(s, m.H);
  const double H2 = 2 * m.H;
  mb::Linearization L;
  L.M.setZero();
  L.D.setZero();
  L.K.setZero();
  // A α'' = −2H Ωz γ − 2H δ' − S δ − lP α − lP v ω/g
  L.M(ALPHA, ALPHA) = alpha_with_B ? c.B : c.A;
  L.D(ALPHA, DELTA) = H2;
  L.K(ALPHA, GAMMA) = H2 * p.Oz;
  L.K(ALPHA, DELTA) = m.S;
  L.K(ALPHA, ALPHA) = c.lP;
  L.f[ALPHA] = -c.lP * s.v0 * s.omega / s.g;
  // −B β'' = 2H Ωz δ − 2H γ' − S γ + lP β − lP v'/g
  L.M(BETA, BETA) = alpha_with_B ? c.A : c.B;
  L.D(BETA, GAMMA) = -H2;
  L.K(BETA, DELTA) = H2 * p.Oz;
  L.K(BETA, GAMMA) = -m.S;
  L.K(BETA, BETA) = c.lP;
  L.f[BETA] = c.lP * s.v_dot / s.g;
  // C2 γ'' = −2H [U cos φ sin ψ + v/R + β' + Ωz α] − R2 γ
  L.M(GAMMA, GAMMA) = c.C2;
  L.D(GAMMA, BETA) = H2;
  L.K(GAMMA, ALPHA) = H2 * p.Oz;
  L.K(GAMMA, GAMMA) = m.R2;
  L.f[GAMMA] = -H2 * (p.c * p.sp + p.vR);
  // C1 δ'' = 2H [U cos φ cos ψ + α' − Ωz β] − R1 δ
  L.M(DELTA, DELTA) = c.C1;
  L.D(DELTA, ALPHA) = -H2;
  L.K(DELTA, BETA) = H2 * p.Oz;
  L.K(DELTA, DELTA) = m.R1;
  L.f[DELTA] = H2 * p.c * p.cp;
  return L;
}

// (2.1) with (2.3), (2.4) and (2.10) substituted, solved for the accelerations: as printed
// (C1 γ'' = M_z1 + Γ_z1, C2 δ'' = M_z2 + Γ_z2) or with the left sides of the last two exchanged.
Coordinates accelerations_21(const mb::Instrument& m, const mb::Support& s, const Coordinates& q, const Coordinates& qd,
                             bool exchanged) {
  const mb::Coefficients c = mb::coefficients(m, s.g);
  const auto G = Printed(s, m.H).gamma(q, qd);
  const auto M = moments_23(m, s, q);
  const double Mz1 = -m.R1 * q[DELTA], Mz2 = -m.R2 * q[GAMMA];  // (2.4)
  Coordinates a{};
  a[ALPHA] = (M[1] + G[1]) / c.A;
  a[BETA] = (-M[0] - G[0]) / c.B;
  a[exchanged ? DELTA : GAMMA] = (Mz1 + G[2]) / c.C1;
  a[exchanged ? GAMMA : DELTA] = (Mz2 + G[3]) / c.C2;
  return a;
}

// (2.11) solved for the accelerations, in its own pairing (A with α, as (2.1) writes it).
Coordinates accelerations_211(const mb::Instrument& m, const mb::Support& s, const Coordinates& q,
                              const Coordinates& qd) {
  const mb::Linearization L = paper_211(m, s, false);
  Eigen::Vector4d x, u;
  for (int i = 0; i < 4; ++i) {
    x[i] = q[i];
    u[i] = qd[i];
  }
  const Eigen::Vector4d a = L.M.diagonal().cwiseInverse().cwiseProduct(L.f - L.D * u - L.K * x);
  return {a[0], a[1], a[2], a[3]};
}

const char* kExactKinematics =
    "the multibody model's exact kinematics (rotation matrices of the Cardan suspension and the housings)";

}  // namespace

std::vector<ClaimRecord> section2_step_claims(const ParamMap& v) {
  const mb::Instrument m = instrument(v, v.at("mu"));
  std::vector<ClaimRecord> out;
  out.push_back(step_claim({.claim = "angular-velocity-2.5",
                            .source = roitenberg_1943({cite::eq(2, 5)}),
                            .statement = "(2.5): gyro 1's absolute angular velocity along x' and y', to first order",
                            .truth = kExactKinematics},
                           "Omega1 along x', y'", 2, [&](double eps) {
                             return step_rung(v, m, eps, 2,
                                              [&](const Draw& d, const mb::Kinematics& k, auto& p, auto& e) {
                                                const Vec3 w = Printed(d.s, m.H).omega1(d.q, d.qd);
                                                p = {w[0], w[1]};
                                                e = {k.omega[0][0], k.omega[0][1]};
                                              });
                           }));
  // The z component: the housing's rate about z is Ω_f·z + δ', and Ω_f·z = Ωζ + α Ωξ + β Ωη to
  // first order; (2.5) keeps Ωζ only.  Γ1y = −H Ω1z carries the omission into (2.8); gyro 2's
  // opposite spin cancels it in the sum (2.10).
  out.push_back(step_claim({.claim = "angular-velocity-2.5-z",
                            .source = roitenberg_1943({cite::eq(2, 5)}),
                            .statement = "(2.5): gyro 1's absolute angular velocity about z, U sin phi + omega + "
                                         "delta', to first order",
                            .truth = kExactKinematics},
                           "Omega1z", 2, [&](double eps) {
                             return step_rung(v, m, eps, 1,
                                              [&](const Draw& d, const mb::Kinematics& k, auto& p, auto& e) {
                                                p = {Printed(d.s, m.H).omega1(d.q, d.qd)[2]};
                                                e = {k.omega[0][2]};
                                              });
                           }));
  out.back().detail +=
      "; (2.5) leaves out alpha Omega_xi + beta Omega_eta = -alpha (U cos phi sin psi + v/R) + beta U cos phi cos "
      "psi, first order in the coordinates; (2.8)'s Gamma1y = -H Omega1z carries it, and gyro 2, spinning the "
      "other way, cancels it in the sum (2.10), which holds against the exact kinematics (moments-2.10)";
  out.push_back(step_claim({.claim = "momentum-2.6",
                            .source = roitenberg_1943({cite::eq(2, 6)}),
                            .statement = "(2.6): gyro 1's own momentum (H, H delta, 0) in x', y', z",
                            .truth = kExactKinematics},
                           "H1", 2, [&](double eps) {
                             return step_rung(v, m, eps, 3,
                                              [&](const Draw& d, const mb::Kinematics& k, auto& p, auto& e) {
                                                const Vec3 h = Printed(d.s, m.H).H1(d.q);
                                                p = {h[0], h[1], h[2]};
                                                e = {k.H[0][0], k.H[0][1], k.H[0][2]};
                                              });
                           }));
  // (2.8) from what it follows from: (2.6) x (2.5) as printed, multiplied out exactly.
  out.push_back(
      step_claim({.claim = "moment-2.8",
                  .source = roitenberg_1943({cite::eqs(2, 7, 8)}),
                  .statement = "(2.8): gyro 1's gyroscopic moment H1 x Omega1 (2.7), to first order",
                  .truth = "the cross product (2.7) of (2.6) and (2.5) as printed, multiplied out"},
                 "Gamma1", 2, [&](double eps) {
                   return step_rung(v, m, eps, 3, [&](const Draw& d, const mb::Kinematics&, auto& p, auto& e) {
                     const Printed pr(d.s, m.H);
                     const Vec3 g = pr.gamma1(d.q, d.qd), h = pr.H1(d.q), w = pr.omega1(d.q, d.qd);
                     p = {g[0], g[1], g[2]};
                     e = {h[1] * w[2] - h[2] * w[1], h[2] * w[0] - h[0] * w[2], h[0] * w[1] - h[1] * w[0]};
                   });
                 }));
  out.push_back(step_claim(
      {.claim = "moments-2.10",
       .source = roitenberg_1943({cite::eq(2, 2), cite::eqs(2, 9, 10)}),
       .statement = "(2.10): the four gyros' moments (2.2) on x', y' and, through the antiparallelograms (2.9), on "
                    "the housing axes z1, z2, to first order",
       .truth = std::string(kExactKinematics) +
                ": each gyro's exact H x Omega, gyro 2 spinning against 1 and turned by -delta, gyro 3 along -y' "
                "(the sign (2.10)'s -2H gamma' fixes; the figure is not in the text) and 4 against it by -gamma"},
      "Gamma", 2, [&](double eps) {
        return step_rung(v, m, eps, 4, [&](const Draw& d, const mb::Kinematics& k, auto& p, auto& e) {
          p = Printed(d.s, m.H).gamma(d.q, d.qd);
          const auto& G = k.gamma;
          e = {G[0][0] + G[1][0] + G[2][0] + G[3][0], G[0][1] + G[1][1] + G[2][1] + G[3][1], G[0][2] - G[1][2],
               G[2][2] - G[3][2]};
        });
      }));
  out.push_back(step_claim(
      {.claim = "moments-2.3",
       .source = roitenberg_1943({cite::eq(2, 3)}),
       .statement = "(2.3): the moments of gravity, of the support's acceleration and of the correction about x', y', "
                    "read as (2.11) reads them (lP beta - lP v'/g - S gamma, -lP alpha - lP v omega/g - S delta: the "
                    "scan's dots on beta, gamma, alpha, delta and the missing one on v are misreadings)",
       .truth = "the multibody model's exact moment about O of every body's weight and inertial force and of the "
                "correction torques"},
      "M", 2, [&](double eps) {
        return step_rung(v, m, eps, 2, [&](const Draw& d, const mb::Kinematics& k, auto& p, auto& e) {
          const auto M = moments_23(m, d.s, d.q);
          p = {M[0], M[1]};
          e = {k.external_moment[0], k.external_moment[1]};
        });
      }));
  return out;
}

std::vector<ClaimRecord> section2_model_claims(const ParamMap& v) {
  const double mu = v.at("mu");
  const mb::Instrument m = instrument(v, mu);
  std::vector<ClaimRecord> out;
  {
    // The substitution is algebra: (2.11)'s accelerations against (2.1)'s at random states.
    double printed = 0, fixed = 0;
    for (const Draw& d : draws(v, 1e-3)) {
      const Coordinates want = accelerations_211(m, d.s, d.q, d.qd);
      const double scale = size(want.data(), 4);
      const Coordinates a = accelerations_21(m, d.s, d.q, d.qd, false), b = accelerations_21(m, d.s, d.q, d.qd, true);
      printed = std::max(printed, norm(a.data(), want.data(), 4) / scale);
      fixed = std::max(fixed, norm(b.data(), want.data(), 4) / scale);
    }
    out.push_back(erratum_claim(
        {.claim = "substitution-2.11",
         .source = roitenberg_1943({cite::eq(2, 1), cite::eq(2, 4), cite::eq(2, 11)}),
         .statement = "(2.11) is (2.3), (2.4) and (2.10) put into (2.1): C1 gamma'' = M_z1 + Gamma_z1, C2 delta'' = "
                      "M_z2 + Gamma_z2",
         .truth = "(2.1) with (2.3), (2.4), (2.10) substituted, solved for the accelerations at 32 random states, "
                  "against (2.11) solved for them"},
        {.printed = "C1 gamma'' = M_z1 + Gamma_z1, C2 delta'' = M_z2 + Gamma_z2",
         .corrected = "C1 delta'' = M_z1 + Gamma_z1, C2 gamma'' = M_z2 + Gamma_z2 (delta turns gyros 1 and 2, whose "
                      "inertia is C1 and whose spring is R1 delta (2.4)), as (2.11) has it",
         .residual_printed = printed,
         .residual_fixed = fixed,
         .what = "of (2.11)'s accelerations, relative"}));
  }
  {
    // (2.1) names A, B the inertias about x', y' and writes A alpha'': the multibody model's
    // mass matrix says which inertia each coordinate carries (α turns about η, x' ⟂ η).
    double printed = 0, fixed = 0;
    for (const Draw& d : draws(v, 1e-3, 4)) {
      const mb::Linearization L = mb::linearize(m, d.s, 0.0);
      const double scale = L.M.cwiseAbs().maxCoeff();
      printed = std::max(printed, (L.M - paper_211(m, d.s, false).M).cwiseAbs().maxCoeff() / scale);
      fixed = std::max(fixed, (L.M - paper_211(m, d.s, true).M).cwiseAbs().maxCoeff() / scale);
    }
    out.push_back(erratum_claim(
        {.claim = "inertias-2.1",
         .source = roitenberg_1943({cite::eq(2, 1)}),
         .statement = "(2.1): A alpha'' = M_y' + Gamma_y', B beta'' = -M_x' - Gamma_x', with A, B the inertias about "
                      "x' and y'",
         .truth = "the multibody model's mass matrix at the zero state, the pendulum's inertias A = 1.25 B"},
        {.printed = "A alpha'', B beta'' (A about x', B about y')",
         .corrected = "B alpha'', A beta'': alpha turns the pendulum about the outer axis eta (y' to first order), "
                      "beta about x'; the same with the names of A and B exchanged, and no matter where A = B",
         .residual_printed = printed,
         .residual_fixed = fixed,
         .what = "of the mass matrix, relative"}));
  }
  // The rest of (2.11): its damping, stiffness and inputs against the multibody model's
  // linearisation, as the inertias (all of them, H fixed) shrink.  What (2.11) leaves out is
  // inertia times the frame's rate (the pendulum's own gyroscopic and centrifugal terms, A Ω_f'):
  // relative to (2.11)'s terms O(mu Omega), order 1 in mu sqrt(kr).  A wrong sign or factor in
  // (2.11) would stay O(1) as mu -> 0.
  const double n = std::sqrt(v.at("k") * v.at("r"));
  std::vector<double> rungs;
  for (double x : halving(mu)) rungs.push_back(x * n);
  out.push_back(ladder_claim(
      {.claim = "multibody-2.11",
       .source = roitenberg_1943({cite::eq(2, 11)}),
       .statement = "(2.11): the equations of motion of the four-gyro vertical, to first order in the coordinates "
                    "(with (2.1)'s inertias as inertias-2.1 corrects them)",
       .truth = "an independent multibody model (pendulum, massless outer ring, four housings with rotors; Kane's "
                "method, exact kinematics) linearised at the zero state, 32 random supports"},
      {.quantity = "(2.11)'s moments",
       .interval = "32 random supports and states (coordinates 1e-3, rates 1e-3 sqrt(kr))",
       .parameter = "mu sqrt(kr)",
       .expected_order = 1.0,
       .rungs = rungs,
       .rung = [&](double x) {
         const mb::Instrument mx = instrument(v, x / n);
         double e = 0, scale = 0;
         for (const Draw& d : draws(v, 1e-3)) {
           const mb::Linearization L = mb::linearize(mx, d.s, 0.0), P = paper_211(mx, d.s, true);
           Eigen::Vector4d q, qd;
           for (int i = 0; i < 4; ++i) {
             q[i] = d.q[i];
             qd[i] = d.q[(i + 1) % 4] * n;
           }
           e = std::max(e, ((L.D - P.D) * qd + (L.K - P.K) * q - (L.f - P.f)).cwiseAbs().maxCoeff());
           scale = std::max(
               scale, (P.D * qd).cwiseAbs().maxCoeff() + (P.K * q).cwiseAbs().maxCoeff() + P.f.cwiseAbs().maxCoeff());
         }
         return LadderRung{e, scale};
       }}));
  return out;
}

}  // namespace gyro::rcases
