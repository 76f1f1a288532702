// SPDX-License-Identifier: MIT
// rime.fluid:surface: CSF surface tension (eq. 19-23) and wall wettability from the contact angle (eq. 18, 24).
module;
#include <algorithm>
#include <cmath>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
export module rime.fluid:surface;
import :state;
import :terms;

export namespace rime {

// eq. 24: M = 0.0026 theta + 0.0461, theta in degrees.
inline double wetting_threshold(double theta_deg) { return 0.0026 * theta_deg + 0.0461; }

// eq. 18, read as: a wall particle is wetted (colour 1) where the liquid's smoothed colour on it,
// sum_f V_f W_wf, reaches M, and dry (colour 0) below; a larger contact angle wets fewer wall particles.
template <int D> struct WallWetting {
  double M;
  double colour(double liquid_cover) const { return liquid_cover >= M ? 1.0 : 0.0; }
};

// The interface's unit normal where it meets a wall at the contact angle theta, pointing into the liquid:
// -(n_w cos(theta) + t sin(theta)), n_w the wall normal (out of the wall), t the wall tangent pointing
// away from the liquid (Brackbill et al. 1992).
template <int D> Vec<D> normal_at_contact_angle(const Vec<D>& n_w, const Vec<D>& t, double theta_rad) {
  return -(n_w * std::cos(theta_rad) + t * std::sin(theta_rad));
}

// The published alternative to eq. 18/24 (Brackbill et al. 1992; Breinlinger et al. 2013): every wall
// particle counts as liquid in the colour, and the unit normal of a liquid particle next to a wall is
// turned to meet it at the static contact angle: nhat_out = n_w cos(theta) + t sin(theta), n_w the wall
// normal (out of the wall) and t the wall tangent pointing away from the liquid.
// Where the surface is nearly parallel to the wall (a film's flat top), t is the direction of the normal's
// lateral part, lattice noise of size |t|: turning by it throws a film thinner than 2h about (`film-at-rest`).
// So the turn is blended in by w = clamp((|t| - t_0) / t_ramp, 0, 1): no turn on a flat top, the full
// turn wherever the surface leans more than 5 degrees.
template <int D> struct ContactAngleNormal {
  double theta_rad;
  double t_0 = 0.0, t_ramp = 0.0;  // 0, 0: the full turn wherever t != 0
  // nhat points into the liquid (eq. 20); the returned normal does too.
  Vec<D> operator()(const Vec<D>& nhat, const Vec<D>& n_w) const {
    const Vec<D> out = -nhat;
    Vec<D> t = out - n_w * out.dot(n_w);
    const double a = t.norm();
    if (a < 1e-9) return nhat;
    t /= a;
    const Vec<D> turned = normal_at_contact_angle<D>(n_w, t, theta_rad);
    const double w = t_ramp > 0.0 ? std::clamp((a - t_0) / t_ramp, 0.0, 1.0) : 1.0;
    if (w >= 1.0) return turned;
    const Vec<D> blend = nhat * (1.0 - w) + turned * w;
    return blend / blend.norm();
  }
};

// eq. 19: smoothed colour cbar_i = sum_j V_j c_j W_ij, the self term V_i c_i W(0) included.
template <int D> struct SmoothedColour {
  double operator()(const Context<D>& c, const Pair<D>& q) const { return c.V(q.j) * c.aux.c[q.j] * q.W; }
  double self(const Context<D>& c, std::size_t i) const { return c.V(i) * c.aux.c[i] * c.W0; }
};

// eq. 20: n_i = sum_j V_j (cbar_j - cbar_i) grad^C_i W_ij; points into the liquid.
// eq. 21: nhat_i = n_i/|n_i| where |n_i| > epsilon/h, else 0. The paper's epsilon = 0.01 admits particles
// about 2h deep whose colour gradient is lattice noise; their curvature is then noise too and a drop at
// rest spins up and breaks (R/dx = 20: kinetic energy x100 in 10 ms). rime's default is 0.05 (stable
// over four capillary times in the Laplace test); 0.2 already cuts real surface particles.
template <int D> struct ColourGradient {
  Vec<D> operator()(const Context<D>& c, const Pair<D>& q) const {
    return q.gradWc * (c.V(q.j) * (c.aux.cbar[q.j] - c.aux.cbar[q.i]));
  }
  static Vec<D> unit(const Vec<D>& n, double h, double epsilon) {
    const double a = n.norm();
    return a > epsilon / h ? Vec<D>(n / a) : Vec<D>::Zero();
  }
};

// The weight of a particle in the surface band, omega = 0 at eq. 21's cut |n| h = epsilon, rising as a
// smoothstep to 1 at epsilon + ramp; ramp = 0: 1 wherever the normal is valid (eq. 21 as a switch). With
// the switch the force jumps where a particle crosses the cut: one that enters the band on the way out
// and leaves it on the way back takes work from the jump, and a free drop's oscillation grows
// (docs/limitations.md).
struct BandWeight {
  double epsilon = 0.0, ramp = 0.0;
  // the switch is tested first: at ramp = 0 the pair loops take no norm
  template <class V> double operator()(const V& n, double h) const { return ramp > 0.0 ? of(n.norm() * h) : 1.0; }
  double of(double value) const {
    if (!(ramp > 0.0)) return 1.0;
    const double x = std::clamp((value - epsilon) / ramp, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  }
};

// eq. 22-23: kappa_i = sum_j V_j (nhat_j - nhat_i) . grad^C_i W_ij and f_i = -(sigma/rho_i) kappa_i n_i.
// With grad_i W (x_ij = x_i - x_j) the paper's leading minus of eq. 22 goes (the paper's signs follow
// grad_j W); the 2-D Laplace test decides the sign: a circular drop must end with its inside pressure
// above the outside by sigma/R. As printed, the sum runs over neighbours whose normal is cut to 0 by
// eq. 21 and the curvature of the layer where normals switch on is wrong by O(1/h); a drop at rest then
// spins up and breaks. So, after Morris (2000), only pairs where both normals are valid count, and the
// sum is renormalised by sum_j V_j W_ij over those pairs (self term included).
// In a single-phase drop the particles only sample the liquid half of the smoothed interface: cbar falls
// from 1 inside to 1/2 at the surface, so the printed force would give about half the Laplace jump; it is
// doubled, as if the missing outer half were there.
// Measured on a drop at rest (R/dx = 10 / 20 / 40): this curvature reads 1.56 / 1.39 / 1.31 / R (the
// normals are valid in a band about 2h deep, and the renormalisation by the zeroth moment does not undo
// that truncation), while sum_i V_i |n_i| over the band is 0.33 / 0.33 / 0.34 per unit length, not 1/2:
// the errors cancel to 1.02 / 0.93 / 0.90 of sigma / R and drift apart as the spacing shrinks.
template <int D> struct ShepardCurvature {
  BandWeight band{};
  struct Sum { double kappa = 0.0, shepard = 0.0; };
  void operator()(const Context<D>& c, const Pair<D>& q, Sum& s) const {
    const auto& nh = c.aux.nhat;
    if (nh[q.j].isZero()) return;  // walls and ice have none
    const double w = band(c.aux.n[q.j], c.k.h);
    s.kappa += w * c.V(q.j) * (nh[q.j] - nh[q.i]).dot(q.gradWc);
    s.shepard += w * c.V(q.j) * q.W;
  }
  // the renormalised sum: div(nhat)_i, negative on a convex surface (nhat points into the liquid)
  static double divergence(const Context<D>& c, std::size_t i, const Sum& s) { return s.kappa / (s.shepard + c.V(i) * c.W0); }
  Vec<D> acceleration(const Context<D>& c, std::size_t i, const Sum& s) const {
    return c.aux.n[i] * (-2.0 * c.k.sigma / c.P.rho[i] * band(c.aux.n[i], c.k.h) * divergence(c, i, s));
  }
};

// The same force made consistent with the pressure gradient it has to balance (SurfaceForce::consistent,
// an option: the contact-angle test keeps ShepardCurvature the default, README).
// The symmetric pressure term gives a particle in a uniform pressure P the push -(2 P / rho_i) s_i,
// s_i = sum_j V_j grad_i W_ij over all its neighbours (walls and ice included): zero inside, pointing into
// the liquid at a free surface. So a = -(2 sigma / rho_i) div(nhat)_i s_i is balanced exactly where
// P = sigma kappa, whatever the particles' arrangement. The divergence of nhat is taken with the
// first-moment correction over the same pairs (both normals valid), each weighted by w_j = V_j |n_j|:
// grad nhat = G M^-1, G = sum_j w_j (nhat_j - nhat_i) (x) grad W_ij, M = sum_j w_j (x_j - x_i) (x) grad W_ij,
// exact for a linear field on the band's one-sided support whatever the weights. Unweighted, the band's
// inner particles (|n| just past the cut, noisy nhat) drove a drop at R/dx = 40 unstable within two
// capillary times. Where M is near-singular (valid neighbours along one line) its trace stands in, as in
// Adami et al. (2010): div = D tr(G) / tr(M). tr(M) is about D |n| in a full support and D |n| / 2 at a
// flat surface; below D |n_i| / 4 (few valid neighbours: a spike, a particle flung off) it is floored
// there, so that noisy normals' divergence of O(1/dx) does not fling the particle further.
template <int D> struct ConsistentCurvature {
  BandWeight band{};
  struct Sum { Mat<D> M = Mat<D>::Zero(), G = Mat<D>::Zero(); Vec<D> s = Vec<D>::Zero(); };
  void operator()(const Context<D>& c, const Pair<D>& q, Sum& s) const {
    const double Vj = c.V(q.j);
    s.s += q.gradW * Vj;
    const auto& nh = c.aux.nhat;
    if (nh[q.j].isZero()) return;
    const double w = Vj * c.aux.n[q.j].norm() * band(c.aux.n[q.j], c.k.h);
    const Vec<D> dn = (nh[q.j] - nh[q.i]) * w;
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) { s.M(a, b) -= q.xij[a] * q.gradW[b] * w; s.G(a, b) += dn[a] * q.gradW[b]; }
  }
  // n_i: |n_i|, the particle's own weight, which sets the floor of tr(M)
  static double divergence(const Sum& s, double n_i) {
    const double tr = s.M.trace();
    const double floor = 0.25 * D * n_i;
    if (tr > floor) {
      Eigen::SelfAdjointEigenSolver<Mat<D>> eig;
      eig.computeDirect(Mat<D>(0.5 * (s.M + s.M.transpose())), Eigen::EigenvaluesOnly);
      if (eig.eigenvalues().minCoeff() > 0.1 * tr / D) return (s.G * s.M.inverse()).trace();
    }
    return tr > 0.0 ? D * s.G.trace() / std::max(tr, floor) : 0.0;
  }
  Vec<D> acceleration(const Context<D>& c, std::size_t i, const Sum& s) const {
    return s.s * (-2.0 * c.k.sigma / c.P.rho[i] * this->band(c.aux.n[i], c.k.h) * divergence(s, c.aux.n[i].norm()));
  }
};

// The consistent closure's curvature and weight along the colour normal (SurfaceForce::consistent_normal,
// an option): a = -(2 sigma / rho_i) div(nhat)_i |s_i| n_i / |n_i|. On a smooth free surface s_i is
// parallel to n_i and this is the consistent force; where they part, at a contact line (s_i sums over
// the wall's particles with the plain gradient, n_i is the corrected gradient of the smoothed colour in
// which walls count as liquid), the force keeps to eq. 23's direction. Measured (R/dx = 20): static
// angles 56.3 / 92.4 / 121.2 deg for 60 / 90 / 120 (along s_i: 58.5 / 94.4 / 134.0); the s_i . n_i
// weight in place of |s_i| gives 114.6 deg at 120 and a mode-2 period 5.1 % long (3.6 % with |s_i|).
template <int D> struct ConsistentNormalCurvature : ConsistentCurvature<D> {
  using typename ConsistentCurvature<D>::Sum;
  Vec<D> acceleration(const Context<D>& c, std::size_t i, const Sum& s) const {
    const Vec<D>& n = c.aux.n[i];  // |n_i| > epsilon / h: the sweep runs only where nhat_i is valid
    const double a = -2.0 * c.k.sigma / c.P.rho[i] * this->band(n, c.k.h) * ConsistentCurvature<D>::divergence(s, n.norm());
    return n * (a * s.s.norm() / n.norm());
  }
};

// Next to a wall, the part of the surface force that pushes into the wall is taken by the wall's
// reaction (without this, contact-line particles at angles below 90 degrees are driven through the wall).
template <int D> Vec<D> without_push_into_wall(Vec<D> a, const Vec<D>& n_w) {
  if (!n_w.isZero()) a -= n_w * std::min(0.0, a.dot(n_w));
  return a;
}

// Adami et al. 2012 wall pressure: p_w = (sum_f p_f W_wf + g . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
// so the wall (and ice) particles of eq. 13 carry the liquid's pressure plus the hydrostatic step.
template <int D> struct WallPressure {
  struct Sum { double pW = 0.0, W = 0.0; };
  void operator()(const Context<D>& c, const Pair<D>& q, Sum& s) const {
    if (c.P.kind[q.j] != Kind::fluid) return;
    s.pW += (c.P.p[q.j] + c.P.rho[q.j] * c.k.g.dot(q.xij)) * q.W;
    s.W += q.W;
  }
  static double pressure(const Sum& s) { return s.W > 0.0 ? s.pW / s.W : 0.0; }
};

// eq. 34, read as Monaghan's XSPH (its reference [17]): the particle moves with
// v_i - beta sum_j m_j v_ij W_ij / ((rho_i + rho_j)/2), liquid pairs only. Applied to the advection
// velocity rather than to v itself, so the smoothing does not depend on the number of steps.
template <int D> struct VelocityCorrection {
  double beta = 0.05;
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    if (P.kind[q.j] != Kind::fluid) return;
    s.dx += (P.v[q.i] - P.v[q.j]) * (-beta * P.m[q.j] * q.W * inverse_mean_density(c, q));
  }
};

}  // namespace rime
