// SPDX-License-Identifier: MIT
// rime.fluid:surface: CSF surface tension (eq. 19-23) and wall wettability from the contact angle (eq. 18, 24).
module;
#include <algorithm>
#include <cmath>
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
    const Vec<D> turned = -(n_w * std::cos(theta_rad) + t * std::sin(theta_rad));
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

// eq. 22-23: kappa_i = sum_j V_j (nhat_j - nhat_i) . grad^C_i W_ij and f_i = -(sigma/rho_i) kappa_i n_i.
// With grad_i W (x_ij = x_i - x_j) the paper's leading minus of eq. 22 goes (the paper's signs follow
// grad_j W); the 2-D Laplace test decides the sign: a circular drop must end with its inside pressure
// above the outside by sigma/R. As printed, the sum runs over neighbours whose normal is cut to 0 by
// eq. 21 and the curvature of the layer where normals switch on is wrong by O(1/h); a drop at rest then
// spins up and breaks. So, after Morris (2000), only pairs where both normals are valid count, and the
// sum is renormalised by sum_j V_j W_ij over those pairs (self term included).
// In a single-phase drop the particles only sample the liquid half of the smoothed interface: cbar falls
// from 1 inside to 1/2 at the surface (exactly 1/2 for a flat one), so |n| integrates to 1/2 across it
// and the printed force gives half the Laplace jump. The force is therefore doubled, as if the missing
// outer half were there (the Laplace test measures it).
template <int D> struct SurfaceTension {
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& nh = c.aux.nhat;
    if (c.P.kind[q.j] == Kind::wall || nh[q.i].isZero() || nh[q.j].isZero()) return;
    s.kappa += c.V(q.j) * (nh[q.j] - nh[q.i]).dot(q.gradWc);
    s.shepard += c.V(q.j) * q.W;
  }
  // Next to a wall, the part of the force that pushes into the wall is taken by the wall's reaction
  // (without this, contact-line particles at angles below 90 degrees are driven through the wall).
  Vec<D> force(const Context<D>& c, std::size_t i, const RateSum<D>& s) const {
    if (c.aux.nhat[i].isZero()) return Vec<D>::Zero();
    const double kappa = s.kappa / (s.shepard + c.V(i) * c.W0);
    Vec<D> f = c.aux.n[i] * (-2.0 * c.k.sigma / c.P.rho[i] * kappa);
    const Vec<D>& n_w = c.aux.wall_normal[i];
    if (!n_w.isZero()) f -= n_w * std::min(0.0, f.dot(n_w));
    return f;
  }
};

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
