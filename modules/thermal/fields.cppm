// SPDX-License-Identifier: MIT
// rime.thermal:fields: the heat model's own data: each particle's conductivities, what a heat term
// reads (HeatContext) and what it sums (HeatSum).
module;
#include <cstddef>
#include <cstdint>
#include <vector>
export module rime.thermal:fields;
export import rime.sph;

export namespace rime {

// Thermal conductivity of each particle, W/(m K), on its two sides: toward colder and toward warmer
// neighbours (they differ only while it freezes or melts, MushyConductivity: its ice then lies on the
// cold side, its liquid on the warm side); and Kirchhoff's potential Phi(T) = int lambda dT, W/m, through
// which two particles of one material conduct where `kirchhoff` is set. `state` packs what a pair needs
// to choose its form into one byte a particle: 0 where the potential is not used (a held particle, or
// `kirchhoff` off), else 0x80 | material << 2 | phase (0 solid, 1 liquid, 2 mushy).
struct Conductivity {
  std::vector<double> cold, warm, potential;
  std::vector<std::uint8_t> state;
  bool kirchhoff = false;
  static constexpr std::uint8_t mushy = 2;
  static std::uint8_t pack(bool potential_used, std::uint8_t material, double phi) {
    if (!potential_used) return 0;
    return static_cast<std::uint8_t>(0x80 | material << 2 | (phi <= 0.0 ? 0 : phi >= 1.0 ? 1 : mushy));
  }
  std::size_t size() const { return cold.size(); }
  void resize(std::size_t N) { cold.resize(N, 0.0); warm.resize(N, 0.0); potential.resize(N, 0.0); state.resize(N, 0); }
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(cold, order); rime::permute(warm, order); rime::permute(potential, order); rime::permute(state, order);
  }
};

// What every heat term sees: the particles, their conductivities and the model constants.
template <int D> struct HeatContext {
  const Particles<D>& P;
  const Conductivity& lambda;
  const FluidConstants<D>& k;
  const std::vector<double>& inv_rho;  // 1/rho_i of this evaluation
  double V(std::size_t j) const { return P.m[j] * inv_rho[j]; }  // V_j = m_j / rho_j
};

// A particle's energy rates, summed over its pairs.
struct HeatSum {
  double de = 0.0;    // pressure work and viscous heating, J/(kg s)
  double heat = 0.0;  // sum_j G_ij (T_j - T_i), W (W/m in 2-D): de gets heat / m_i once the pairs are summed
};

}  // namespace rime
