// SPDX-License-Identifier: GPL-3.0-or-later
// Musculotendon law: S = S_iso(gamma) + S_aniso(gamma) + gamma S_act (Eqs. 2-6), pushed to
// P = F S with the consistent tangent dP/dF built from dS/dC in closed form; the bone's
// compressible neo-Hookean law the same way.
#include "mumodel/mechanics/material.hpp"

#include <cmath>

#include "mumodel/errors.hpp"

namespace mumodel::mechanics {

TissueParams Material::at(double g) const {
  auto mix = [g](double t, double m) { return (1.0 - g) * t + g * m; };
  return {mix(tendon.c1, muscle.c1), mix(tendon.c2, muscle.c2), mix(tendon.c3, muscle.c3),
          mix(tendon.c4, muscle.c4), mix(tendon.c5, muscle.c5), mix(tendon.c6, muscle.c6)};
}

static TissueParams read_tissue(Config c, const TissueParams& def, const std::string& which) {
  TissueParams t;
  t.c1 = c.number("c1", def.c1, Range::at_least(0), "Pa", which + " Mooney-Rivlin c1 (Eq. 2)");
  t.c2 = c.number("c2", def.c2, Range::at_least(0), "Pa", which + " Mooney-Rivlin c2 (Eq. 2)");
  t.c3 = c.number("c3", def.c3, Range::at_least(0), "Pa", which + " fibre coefficient c3 (Eq. 3)");
  // Exponents below 2 make the fibre tangent unbounded at I4 = 1.
  t.c4 = c.number("c4", def.c4, Range::at_least(2), "1", which + " fibre exponent c4 (Eq. 3), >= 2");
  t.c5 = c.number("c5", def.c5, Range::at_least(0), "Pa", which + " fibre coefficient c5 (Eq. 3)");
  t.c6 = c.number("c6", def.c6, Range::at_least(2), "1", which + " fibre exponent c6 (Eq. 3), >= 2");
  return t;
}

Material read_material(Config& cfg) {
  const Material d;  // the defaults
  Material m;
  m.muscle = read_tissue(cfg.child("muscle"), d.muscle, "muscle");
  m.tendon = read_tissue(cfg.child("tendon"), d.tendon, "tendon");
  m.penalty = cfg.number("penalty", d.penalty, Range::at_least(0), "Pa",
                         "volumetric penalty c of Eq. 2 (the same in tendon and muscle)");
  m.s_max = cfg.number("S_max", d.s_max, Range::at_least(0), "Pa", "peak isometric stress S_max (Eq. 4)");
  m.lambda_opt =
      cfg.number("lambda_opt", d.lambda_opt, Range::positive(), "1", "optimal fibre stretch (Eq. 5)");
  m.w_asc =
      cfg.number("w_asc", d.w_asc, Range::positive(), "1", "force-length width, ascending branch (Eq. 5)");
  m.w_dsc =
      cfg.number("w_dsc", d.w_dsc, Range::positive(), "1", "force-length width, descending branch (Eq. 5)");
  m.v_asc = cfg.number("v_asc", d.v_asc, Range::at_least(1), "1",
                       "force-length exponent, ascending branch (Eq. 5)");
  m.v_dsc = cfg.number("v_dsc", d.v_dsc, Range::at_least(1), "1",
                       "force-length exponent, descending branch (Eq. 5)");
  const double all[] = {m.muscle.c1, m.muscle.c2, m.muscle.c3, m.muscle.c4, m.muscle.c5, m.muscle.c6,
                        m.tendon.c1, m.tendon.c2, m.tendon.c3, m.tendon.c4, m.tendon.c5, m.tendon.c6,
                        m.penalty,   m.s_max,     m.lambda_opt, m.w_asc,   m.w_dsc,    m.v_asc, m.v_dsc};
  for (double v : all) require_input(std::isfinite(v), cfg.source() + ": material values must be finite");
  require_input(m.muscle.c1 + m.muscle.c2 > 0 && m.tendon.c1 + m.tendon.c2 > 0,
                cfg.source() + ": c1 + c2 must be > 0 in muscle and tendon (no shear stiffness otherwise)");
  return m;
}

Material read_bone(Config& cfg) {
  const Material d;  // the defaults: mandibular cortical bone
  Material m;
  m.law = Law::bone;
  m.penalty = m.s_max = 0;
  m.E = cfg.number("E", d.E, Range::positive(), "Pa", "bone Young's modulus");
  m.nu = cfg.number("nu", d.nu, Range{-1.0, 0.5, true, true}, "1", "bone Poisson's ratio, in (-1, 0.5)");
  require_input(std::isfinite(m.E), cfg.where("E") + ": Young's modulus must be finite");
  return m;
}

double bone_mu(const Material& m) { return m.E / (2.0 * (1.0 + m.nu)); }
double bone_lambda(const Material& m) { return m.E * m.nu / ((1.0 + m.nu) * (1.0 - 2.0 * m.nu)); }

double cancelling_stress(const Material& m, double gamma) {
  if (m.law == Law::bone) return 2.0 * bone_mu(m) + std::abs(bone_lambda(m));
  const TissueParams t = m.at(gamma);
  return 2.0 * (t.c1 + 2.0 * t.c2) + 2.0 * m.penalty;
}

double force_length(const Material& m, double lambda, double* dfl) {
  const double r = lambda / m.lambda_opt - 1.0;
  const bool asc = r < 0;
  const double w = asc ? m.w_asc : m.w_dsc, v = asc ? m.v_asc : m.v_dsc;
  const double y = std::abs(r) / w;
  const double fl = std::exp(-std::pow(y, v));
  if (dfl) {
    // d/dlambda of -|y|^v = -v y^(v-1) sign(r) / (w lambda_opt); zero at r = 0 since v >= 1
    // (v = 1 has a kink there; the one-sided value is taken).
    const double dy = (asc ? -1.0 : 1.0) / (w * m.lambda_opt);
    *dfl = -fl * v * (y > 0 ? std::pow(y, v - 1.0) : (v == 1.0 ? 1.0 : 0.0)) * dy;
  }
  return fl;
}

namespace {
// Scalar response functions of I4 for the fibre (Eq. 3) and active (Eq. 4) parts:
// S gets 2 psi'(I4) M + beta(I4) M, the material tangent 4 psi'' M(x)M + 2 beta' M(x)M.
struct FibreTerms {
  double s = 0;   // coefficient of M in S
  double ds = 0;  // d s / d I4
};

FibreTerms fibre_terms(const Material& m, const TissueParams& t, double I4, double gamma, double alpha) {
  FibreTerms f;
  if (I4 >= 1.0) {
    const double x = I4 - 1.0;
    auto term = [x](double c, double e, double* d) {
      // c e x^(e-1) and its derivative; e >= 2 keeps both bounded at x = 0.
      *d += c * e * (e - 1.0) * (e == 2.0 ? 1.0 : std::pow(x, e - 2.0));
      return c * e * std::pow(x, e - 1.0);
    };
    double d = 0;
    const double p1 = term(t.c3, t.c4, &d) + term(t.c5, t.c6, &d);
    f.s += 2.0 * p1;
    f.ds += 2.0 * d;
  }
  const double k = m.s_max * alpha * gamma;
  if (k != 0.0) {
    const double lam = std::sqrt(I4);
    double dfl = 0;
    const double fl = force_length(m, lam, &dfl);
    f.s += k * fl / I4;
    f.ds += k * (dfl / (2.0 * lam) / I4 - fl / (I4 * I4));
  }
  return f;
}
}  // namespace

namespace {
// S = mu (I - C^-1) + lambda ln J C^-1 and CC = lambda C^-1 (x) C^-1 + 2 (mu - lambda ln J) I_{C^-1}.
void bone_stress_tangent(const Material& m, const Mat3& F, StressTangent& out, bool with_tangent) {
  const double mu = bone_mu(m), lam = bone_lambda(m);
  const Mat3 C = F.transpose() * F;
  const double lnJ = std::log(F.determinant());
  const Mat3 Ci = C.inverse();
  const Mat3 S = mu * (Mat3::Identity() - Ci) + lam * lnJ * Ci;
  out.P = F * S;
  if (!with_tangent) return;
  const double g = mu - lam * lnJ;
  double CC[3][3][3][3];
  for (int I = 0; I < 3; ++I)
    for (int Jj = 0; Jj < 3; ++Jj)
      for (int K = 0; K < 3; ++K)
        for (int L = 0; L < 3; ++L)
          CC[I][Jj][K][L] = lam * Ci(I, Jj) * Ci(K, L) + g * (Ci(I, K) * Ci(Jj, L) + Ci(I, L) * Ci(Jj, K));
  // A_iJkL = delta_ik S_JL + F_iI CC_IJLN F_kN, as for the muscle.
  for (int i = 0; i < 3; ++i)
    for (int Jj = 0; Jj < 3; ++Jj)
      for (int k = 0; k < 3; ++k)
        for (int L = 0; L < 3; ++L) {
          double v = i == k ? S(Jj, L) : 0.0;
          for (int I = 0; I < 3; ++I)
            for (int N = 0; N < 3; ++N) v += F(i, I) * CC[I][Jj][L][N] * F(k, N);
          out.A(3 * i + Jj, 3 * k + L) = v;
        }
}
}  // namespace

void stress_tangent(const Material& m, const Mat3& F, const Vec3& a0, double gamma, double alpha,
                    StressTangent& out, bool with_tangent) {
  if (m.law == Law::bone) return bone_stress_tangent(m, F, out, with_tangent);
  const TissueParams t = m.at(gamma);
  const double c = m.penalty;
  const double d = 2.0 * (t.c1 + 2.0 * t.c2);  // stress-free reference (Eq. 2)
  const Mat3 C = F.transpose() * F;
  const double J = F.determinant();
  const Mat3 Ci = C.inverse();
  const double I1 = C.trace();
  const double I4 = a0.dot(C * a0);
  const Mat3 M = a0 * a0.transpose();
  const double h = c * J * (J - 1.0) - 0.5 * d;
  const FibreTerms fib = fibre_terms(m, t, I4, gamma, alpha);

  // Eq. 2 + Eq. 3 + gamma * Eq. 4.
  const Mat3 S = 2.0 * ((t.c1 + I1 * t.c2) * Mat3::Identity() - t.c2 * C + h * Ci) + fib.s * M;
  out.P = F * S;
  if (!with_tangent) return;

  // Material tangent CC_IJKL = 2 dS_IJ/dC_KL:
  //   4 c2 (I(x)I - II) + 2 J h'(J) C^-1(x)C^-1 - 4 h I_{C^-1} + 2 s'(I4) M(x)M.
  const double dh = c * (2.0 * J - 1.0);
  double CC[3][3][3][3];
  for (int I = 0; I < 3; ++I)
    for (int Jj = 0; Jj < 3; ++Jj)
      for (int K = 0; K < 3; ++K)
        for (int L = 0; L < 3; ++L) {
          const double dIK = I == K, dJL = Jj == L, dIL = I == L, dJK = Jj == K, dIJ = I == Jj, dKL = K == L;
          double v = 4.0 * t.c2 * (dIJ * dKL - 0.5 * (dIK * dJL + dIL * dJK));
          v += 2.0 * J * dh * Ci(I, Jj) * Ci(K, L);
          v -= 2.0 * h * (Ci(I, K) * Ci(Jj, L) + Ci(I, L) * Ci(Jj, K));
          v += 2.0 * fib.ds * M(I, Jj) * M(K, L);
          CC[I][Jj][K][L] = v;
        }
  // A_iJkL = delta_ik S_JL + F_iI CC_IJLN F_kN.
  double T[3][3][3][3];  // T_iJLN = F_iI CC_IJLN
  for (int i = 0; i < 3; ++i)
    for (int Jj = 0; Jj < 3; ++Jj)
      for (int L = 0; L < 3; ++L)
        for (int N = 0; N < 3; ++N)
          T[i][Jj][L][N] = F(i, 0) * CC[0][Jj][L][N] + F(i, 1) * CC[1][Jj][L][N] + F(i, 2) * CC[2][Jj][L][N];
  for (int i = 0; i < 3; ++i)
    for (int Jj = 0; Jj < 3; ++Jj)
      for (int k = 0; k < 3; ++k)
        for (int L = 0; L < 3; ++L) {
          double v = T[i][Jj][L][0] * F(k, 0) + T[i][Jj][L][1] * F(k, 1) + T[i][Jj][L][2] * F(k, 2);
          if (i == k) v += S(Jj, L);
          out.A(3 * i + Jj, 3 * k + L) = v;
        }
}

double passive_energy(const Material& m, const Mat3& F, const Vec3& a0, double gamma) {
  if (m.law == Law::bone) {
    const double lnJ = std::log(F.determinant()), mu = bone_mu(m), lam = bone_lambda(m);
    return 0.5 * mu * ((F.transpose() * F).trace() - 3.0) - mu * lnJ + 0.5 * lam * lnJ * lnJ;
  }
  const TissueParams t = m.at(gamma);
  const Mat3 C = F.transpose() * F;
  const double J = F.determinant();
  const double I1 = C.trace();
  const double I2 = 0.5 * (I1 * I1 - (C * C).trace());
  const double I4 = a0.dot(C * a0);
  const double d = 2.0 * (t.c1 + 2.0 * t.c2);
  double W = t.c1 * (I1 - 3) + t.c2 * (I2 - 3) + m.penalty * (J - 1) * (J - 1) - d * std::log(J);
  if (I4 >= 1.0) W += t.c3 * std::pow(I4 - 1, t.c4) + t.c5 * std::pow(I4 - 1, t.c6);
  return W;
}

}  // namespace mumodel::mechanics
