#pragma once
// The CPU solver's passes that depend on the scene's features (kernel, viscosity, δ-SPH,
// shifting, phase model): the force evaluation, the open boundaries' buffer extrapolation and
// the pressure a frame reports. CpuSolver<D> (cpu_solver.hpp) owns the state and the integration
// and is compiled once per dimension; only these passes are compiled once per feature
// combination (docs/architecture.md, "Adding a physics term"), and the solver calls them through
// one virtual call per pass.
#include <array>
#include <cstdint>
#include <vector>

#include "sph/engine/cell_list.hpp"
#include "sph/engine/cpu/interaction_loop.hpp"
#include "sph/engine/pair_params.hpp"
#include "sph/model/particles.hpp"
#include "sph/physics/open_boundary.hpp"

namespace sph::cpu {

// A fluid particle the forces move: not a buffer particle, not parked (open boundaries).
template <int D>
bool moved_by_forces(const ParticleStore<D>& s, std::size_t i) {
  const std::uint8_t z = s.zone.empty() ? std::uint8_t(Zone::kFluid) : s.zone[i];
  return s.kind[i] == std::uint8_t(ParticleKind::kFluid) && integrates_forces(z);
}

template <int D>
class CpuPasses {
 public:
  virtual ~CpuPasses() = default;

  // The pressure each particle shows its neighbours, then every particle's rates.
  virtual void evaluate(const ParticleStore<D>& s, const CellList<D>& cells, const std::array<float, D>& gravity,
                        std::vector<float>& pressure, Derivatives<D>& out) const = 0;
  // Open boundaries, after a sort and force evaluation: each buffer particle's extrapolated
  // pressure (inlet) or velocity (outlet), from the Shepard sums of the fluid around its mirror
  // point (open_boundary.hpp); the outlet's density from its prescribed pressure.
  virtual void extrapolate_buffers(ParticleStore<D>& s, const CellList<D>& cells, const OpenBoundaryPlanes& planes,
                                   const OutletPressure& outlet) const = 0;
  // The pressure a frame reports for a particle of density rho.
  virtual float frame_pressure(float rho, bool fluid, int phase) const = 0;

  // What the integration needs to know of the features.
  bool multiphase = false, shifting = false;
  double nu_max = 0;  // the largest kinematic viscosity the Δt_ν limit sees (0 without laminar)
};

template <class F>
class FeaturePasses final : public CpuPasses<F::dim> {
  static constexpr int D = F::dim;

 public:
  FeaturePasses(const SimulationConfig& cfg, const ResolvedParams& prm)
      : pair_(make_pair_params<F>(cfg, prm)), eos_(float(cfg.rho0), float(prm.c0), float(cfg.gamma)) {
    this->multiphase = F::multiphase;
    this->shifting = F::shifting;
    this->nu_max = max_kinematic_viscosity<F>(cfg);
  }

  void evaluate(const ParticleStore<D>& s, const CellList<D>& cells, const std::array<float, D>& gravity,
                std::vector<float>& pressure, Derivatives<D>& out) const override {
    compute_pressure<F>(s, eos_, pair_, pressure);
    compute_interactions<F>(s, pressure, cells, pair_, gravity, out);
  }

  float frame_pressure(float rho, bool fluid, int phase) const override {
    if constexpr (F::multiphase) return sph::frame_pressure(pair_, rho, fluid, phase);
    else return eos_.pressure(rho);
  }

  void extrapolate_buffers(ParticleStore<D>& s, const CellList<D>& cells, const OpenBoundaryPlanes& planes,
                           const OutletPressure& outlet) const override {
    const std::ptrdiff_t n = std::ptrdiff_t(cells.active());
    const float support2 = 4.f * pair_.h * pair_.h;
    const auto& g = cells.grid;
    const auto phase_of = [&](std::size_t i) { return F::multiphase ? int(s.phase[i]) : 0; };
#pragma omp parallel for schedule(dynamic, 64)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      if (s.kind[i] != std::uint8_t(ParticleKind::kFluid) || !is_buffer(s.zone[i])) continue;
      const std::uint8_t z = s.zone[i];
      std::array<int, D> c;
      float o[D];
      for (int d = 0; d < D; ++d) {
        const double q = d == 0 ? mirror_x(planes, z, s.pos[0][i]) : s.pos[d][i];
        c[d] = g.coord(d, q);
        o[d] = float(q - (g.origin[d] + c[d] * g.cell_size[d]));
      }
      MirrorSums<D> ms;
      cells.for_each_cell(c, true, [&](std::uint32_t b0, std::uint32_t b1, const std::array<float, D>& shift) {
        for (std::uint32_t b = b0; b < b1; ++b) {
          if (!moved_by_forces(s, b)) continue;
          float r2 = 0.f;
          for (int d = 0; d < D; ++d) {
            const float r = o[d] + shift[d] - cells.offset[d][b];
            r2 += r * r;
          }
          if (r2 >= support2) continue;
          Vec<D> v;
          for (int d = 0; d < D; ++d) v[d] = s.vel[d][b];
          add_mirror_neighbour(pair_, eos_, r2, s.rho[b], phase_of(b), v, ms);
        }
      });
      if (!ms.enough()) continue;
      Vec<D> v;
      for (int d = 0; d < D; ++d) v[d] = s.vel[d][i];
      buffer_state(pair_, eos_, outlet, ms, z, phase_of(std::size_t(i)), float(s.pos[D - 1][i]), v, s.rho[i]);
      for (int d = 0; d < D; ++d) s.vel[d][i] = v[d];
    }
  }

 private:
  PairParams<F> pair_;
  TaitEos eos_;
};

}  // namespace sph::cpu
