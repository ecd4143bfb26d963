#pragma once
// The OpenMP loop over particle pairs. It owns iteration and memory; every formula it applies
// is in physics/fluid_interaction.hpp. Each particle gathers from its neighbours (no scatter),
// so threads never write the same particle and the result does not depend on the thread count.
#include <cstddef>
#include <vector>

#include "sph/engine/cell_list.hpp"
#include "sph/engine/particles.hpp"
#include "sph/physics/fluid_interaction.hpp"

namespace sph::cpu {

// Per-particle results of one force evaluation.
template <int D>
struct Derivatives {
  std::array<std::vector<float>, D> acc;  // m/s², body force included for fluid
  std::vector<float> drho;                // kg/m³/s
  std::vector<float> visc_max;            // m/s (fluid; 0 for boundary)

  void resize(std::size_t n) {
    for (auto& a : acc) a.resize(n);
    drho.resize(n);
    visc_max.resize(n);
  }
};

template <class F>
void compute_pressure(const ParticleStore<F::dim>& s, const TaitEos& eos,
                      std::vector<float>& pressure) {
  const std::ptrdiff_t n = std::ptrdiff_t(s.size());
  pressure.resize(s.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) pressure[i] = eos.pressure(s.rho[i]);
}

template <class F>
void compute_interactions(const ParticleStore<F::dim>& s, const std::vector<float>& pressure,
                          const CellList<F::dim>& cells, const PairParams<F>& prm,
                          const std::array<float, F::dim>& gravity, Derivatives<F::dim>& out) {
  constexpr int D = F::dim;
  const std::ptrdiff_t n = std::ptrdiff_t(s.size());
  out.resize(s.size());
  const float support2 = 4.f * prm.h * prm.h;

  const double* px[D];
  const float* vx[D];
  for (int d = 0; d < D; ++d) {
    px[d] = s.pos[d].data();
    vx[d] = s.vel[d].data();
  }
  const float* rho = s.rho.data();
  const float* prs = pressure.data();
  const std::uint8_t* kind = s.kind.data();

#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t a = 0; a < n; ++a) {
    std::array<int, D> c;
    double pa[D];
    for (int d = 0; d < D; ++d) {
      pa[d] = px[d][a];
      c[d] = cells.grid.coord(d, pa[d]);
    }
    ParticleState<D> sa;
    for (int d = 0; d < D; ++d) sa.vel[d] = vx[d][a];
    sa.rho = rho[a];
    sa.pressure = prs[a];
    const bool a_fluid = kind[a] == std::uint8_t(ParticleKind::kFluid);

    if (a_fluid) {
      FluidAccumulator<D> acc;
      cells.for_each_range(c, false, [&](std::uint32_t b0, std::uint32_t b1,
                                         const std::array<double, D>& shift) {
        double base[D];
        for (int d = 0; d < D; ++d) base[d] = pa[d] + shift[d];
        for (std::uint32_t b = b0; b < b1; ++b) {
          Vec<D> r;
          for (int d = 0; d < D; ++d) r[d] = float(base[d] - px[d][b]);
          const float r2 = dot(r, r);
          if (r2 >= support2 || std::ptrdiff_t(b) == a) continue;
          ParticleState<D> sb;
          for (int d = 0; d < D; ++d) sb.vel[d] = vx[d][b];
          sb.rho = rho[b];
          sb.pressure = prs[b];
          fluid_pair<F>(prm, r, r2, sa, sb, kind[b] == std::uint8_t(ParticleKind::kFluid), acc);
        }
      });
      for (int d = 0; d < D; ++d) out.acc[d][a] = acc.acc[d] + gravity[d];
      out.drho[a] = acc.drho;
      out.visc_max[a] = acc.visc_max;
    } else {
      float drho = 0.f;
      cells.for_each_range(c, true, [&](std::uint32_t b0, std::uint32_t b1,
                                        const std::array<double, D>& shift) {
        double base[D];
        for (int d = 0; d < D; ++d) base[d] = pa[d] + shift[d];
        for (std::uint32_t b = b0; b < b1; ++b) {
          Vec<D> r;
          for (int d = 0; d < D; ++d) r[d] = float(base[d] - px[d][b]);
          const float r2 = dot(r, r);
          if (r2 >= support2) continue;
          Vec<D> v_ab;
          for (int d = 0; d < D; ++d) v_ab[d] = sa.vel[d] - vx[d][b];
          drho += boundary_fluid_pair<F>(prm, r, r2, v_ab);
        }
      });
      for (int d = 0; d < D; ++d) out.acc[d][a] = 0.f;
      out.drho[a] = drho;
      out.visc_max[a] = 0.f;
    }
  }
}

}  // namespace sph::cpu
