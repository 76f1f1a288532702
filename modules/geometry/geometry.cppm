// SPDX-License-Identifier: MIT
// rime.geometry: droplets, wall slabs and boxes sampled on a square (cubic) lattice of spacing dx.
module;
#include <array>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>
export module rime.geometry;
export import rime.math;

export namespace rime {

// A disc (2-D) or ball (3-D), optionally cut by the plane x_D = floor: only the part above it.
template <int D> struct Ball {
  Vec<D> centre;
  double radius;
  double floor = -std::numeric_limits<double>::infinity();
};
template <int D> struct Box { Vec<D> lo, hi; };                  // axis-aligned

// Area (2-D) or volume (3-D) of the part above the floor, m^D: a circular segment or a spherical cap.
template <int D> double measure(const Ball<D>& b) {
  const double R = b.radius, d = std::clamp(b.centre[D - 1] - b.floor, -R, R);  // centre height above the cut
  const double k = R - d;                                                      // height of the part below
  // (R - d)(R + d), not R^2 - d^2: with FMA contraction the latter is R^2 - round(d^2), negative at d = R
  if constexpr (D == 2) return pi * R * R - (R * R * std::acos(d / R) - d * std::sqrt((R - d) * (R + d)));
  else return 4.0 / 3.0 * pi * R * R * R - pi * k * k * (3.0 * R - k) / 3.0;
}
template <int D> double measure(const Box<D>& b) { return (b.hi - b.lo).prod(); }

namespace detail {
// Calls f(offset) for every lattice point (k + 1/2) dx, k in [0, n_a), on each axis a.
template <int D, class F> void for_each_lattice_point(const std::array<long, D>& n, double dx, F&& f) {
  std::array<long, D> k{};
  while (true) {
    Vec<D> offset;
    for (int a = 0; a < D; ++a) offset[a] = (static_cast<double>(k[a]) + 0.5) * dx;
    f(offset);
    int a = 0;
    while (a < D && ++k[a] == n[a]) k[a++] = 0;
    if (a == D) return;
  }
}
inline void check_spacing(double dx) { require(dx > 0.0 && std::isfinite(dx), "dx", dx, "> 0"); }
}  // namespace detail

// Lattice points inside the ball, placed symmetrically about its centre.
template <int D> std::vector<Vec<D>> sample(const Ball<D>& b, double dx) {
  detail::check_spacing(dx);
  require(b.radius > 0.0 && std::isfinite(b.radius), "droplet radius", b.radius, "> 0 m");
  const long half = static_cast<long>(std::ceil(b.radius / dx));
  std::array<long, D> n; n.fill(2 * half);
  std::vector<Vec<D>> points;
  const Vec<D> corner = b.centre - Vec<D>::Constant(static_cast<double>(half) * dx);
  detail::for_each_lattice_point<D>(n, dx, [&](const Vec<D>& o) {
    const Vec<D> x = corner + o;
    if ((x - b.centre).norm() < b.radius && x[D - 1] > b.floor) points.push_back(x);
  });
  return points;
}

// Lattice cell centres filling the box; its edges must be whole multiples of dx.
template <int D> std::vector<Vec<D>> sample(const Box<D>& b, double dx) {
  detail::check_spacing(dx);
  std::array<long, D> n;
  for (int a = 0; a < D; ++a) {
    const double cells = (b.hi[a] - b.lo[a]) / dx;
    n[a] = std::lround(cells);
    if (n[a] <= 0 || std::abs(cells - static_cast<double>(n[a])) > 1e-6)
      throw InputError("box edge " + std::to_string(b.hi[a] - b.lo[a]) + " m on axis " + std::to_string(a) +
                       " is not a positive whole multiple of dx = " + std::to_string(dx) + " m");
  }
  std::vector<Vec<D>> points;
  detail::for_each_lattice_point<D>(n, dx, [&](const Vec<D>& o) { points.push_back(b.lo + o); });
  return points;
}

// Layers a wall needs so that a fluid particle touching it has a full kernel support.
inline int wall_layers(double support, double dx) { return static_cast<int>(std::ceil(support / dx - 1e-9)); }

// A wall slab whose top face is the plane x_D = top, centred on the axis x_1..x_{D-1} = 0.
template <int D> Box<D> wall_slab(double width, double top, int layers, double dx) {
  require(width > 0.0, "wall width", width, "> 0 m");
  Vec<D> lo = Vec<D>::Constant(-0.5 * width), hi = Vec<D>::Constant(0.5 * width);
  lo[D - 1] = top - layers * dx;
  hi[D - 1] = top;
  return {lo, hi};
}

}  // namespace rime
