#pragma once
// The CPU backend's solver in D dimensions (private to core/): the particle state, the sort, the
// integrators, the guard and the open boundaries' zone changes. It is compiled once per
// dimension; what depends on the scene's features comes from its passes (feature_passes.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/cpu/feature_passes.hpp"
#include "engine/step_algorithm.hpp"
#include "sph/engine/cell_list.hpp"
#include "sph/engine/cpu/interaction_loop.hpp"
#include "sph/engine/guard.hpp"
#include "sph/engine/pair_params.hpp"
#include "sph/engine/particle_step.hpp"
#include "sph/model/particles.hpp"
#include "sph/engine/solver.hpp"
#include "sph/physics/open_boundary.hpp"

namespace sph::cpu {

template <int D>
class CpuSolver final : public Solver {
 public:
  CpuSolver(const SimulationConfig& cfg, const ResolvedParams& prm, const InitialParticles& scene,
            std::unique_ptr<const CpuPasses<D>> passes)
      : cfg_(cfg), prm_(prm), passes_(std::move(passes)) {
    const std::size_t n = scene.size();
    for (int d = 0; d < D; ++d) {
      s_.pos[d].resize(n);
      s_.vel[d].resize(n);
      gravity_[d] = float(cfg.gravity[d]);
    }
    s_.rho = scene.rho;
    s_.kind = scene.kind;
    s_.body = scene.body;
    if (passes_->multiphase) {
      if (scene.phase.size() != n) throw std::invalid_argument("a two-phase solver needs each particle's phase");
      s_.phase = scene.phase;
      scene_phase_ = scene.phase;
    }
    if (cfg.open_boundary.enabled) {
      if (scene.zone.size() != n) throw std::invalid_argument("an open-boundary solver needs each particle's zone");
      s_.zone = scene.zone;
      planes_ = open_boundary_planes(cfg, prm.h);
      outlet_ = make_outlet_pressure(cfg);
      fluctuation_ = make_inlet_fluctuation(cfg);
    }
    s_.id.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < D; ++d) {
        s_.pos[d][i] = scene.pos[i][d];
        s_.vel[d][i] = float(scene.vel[i][d]);
      }
      s_.id[i] = std::uint32_t(i);
    }
    motions_ = make_motions(scene);
    limits_ = make_state_limits<D>(cfg, prm);
    // Verlet's n-1 state starts equal to the initial state; Symplectic's start-of-step copy.
    for (int d = 0; d < D; ++d) s_.vel_old[d] = s_.vel[d];
    s_.rho_old = s_.rho;
    if (cfg.integrator == IntegratorType::kSymplectic)
      for (int d = 0; d < D; ++d) s_.pos_old[d] = s_.pos[d];

    cells_.grid = CellGrid<D>::make(limits_, 2.0 * prm.h);
  }

  double time() const override { return clock_.t; }
  long steps() const override { return clock_.steps; }
  std::string device() const override { return "cpu"; }

  StepResult step(double dt_cap) override { return take_step(*this, cfg_, dt_cap); }

  Frame frame() const override {
    Frame f;
    f.time = clock_.t;
    const std::size_t n = s_.size();
    f.n = n;
    f.pos.assign(3 * n, 0.0);
    f.vel.assign(3 * n, 0.f);
    f.rho.resize(n);
    f.pressure.resize(n);
    f.kind.resize(n);
    if (passes_->multiphase) f.phase.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = s_.id[i];
      for (int d = 0; d < D; ++d) {
        f.pos[3 * k + d] = s_.pos[d][i];
        f.vel[3 * k + d] = s_.vel[d][i];
      }
      f.rho[k] = s_.rho[i];
      f.kind[k] = frame_type(s_.kind[i] == std::uint8_t(ParticleKind::kFluid), zone(i));
      if (passes_->multiphase) f.phase[k] = s_.phase[i];
      f.pressure[k] = passes_->frame_pressure(s_.rho[i], is_fluid(i), phase_of(i));
    }
    if (open()) drop_parked(f);
    return f;
  }

  ForceSnapshot forces() override {
    sort_and_evaluate();
    ForceSnapshot f;
    const std::size_t n = s_.size();
    f.n = n;
    f.acc.assign(3 * n, 0.f);
    f.drho.resize(n);
    if (passes_->shifting) f.shift.assign(3 * n, 0.f);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = s_.id[i];
      for (int d = 0; d < D; ++d) f.acc[3 * k + d] = der_.acc[d][i];
      f.drho[k] = der_.drho[i];
      if (passes_->shifting)
        for (int d = 0; d < D; ++d) f.shift[3 * k + d] = is_fluid(i) ? der_.shift_dr[d][i] : 0.f;
    }
    return f;
  }

  Checkpoint checkpoint() const override {
    Checkpoint c;
    c.time = clock_.t;
    c.steps = clock_.steps;
    const std::size_t n = s_.size();
    c.n = n;
    c.pos.assign(3 * n, 0.0);
    c.vel.assign(3 * n, 0.f);
    c.vel_old.assign(3 * n, 0.f);
    c.rho.resize(n);
    c.rho_old.resize(n);
    c.kind.resize(n);
    c.body.resize(n);
    if (open()) c.zone.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = s_.id[i];
      if (open()) c.zone[k] = s_.zone[i];
      for (int d = 0; d < D; ++d) {
        c.pos[3 * k + d] = s_.pos[d][i];
        c.vel[3 * k + d] = s_.vel[d][i];
        c.vel_old[3 * k + d] = s_.vel_old[d][i];
      }
      c.rho[k] = s_.rho[i];
      c.rho_old[k] = s_.rho_old[i];
      c.kind[k] = s_.kind[i];
      c.body[k] = s_.body[i];
    }
    return c;
  }

  void restore(const Checkpoint& c) override {
    const std::size_t n = s_.size();
    if (c.n != n)
      throw std::invalid_argument("the checkpoint holds " + std::to_string(c.n) + " particles, the case " +
                                  std::to_string(n));
    if (open() && c.zone.size() != n)
      throw std::invalid_argument("the checkpoint has no open-boundary zones, the case has open boundaries");
    for (std::size_t k = 0; k < n; ++k) {
      if (open()) s_.zone[k] = c.zone[k];
      for (int d = 0; d < D; ++d) {
        s_.pos[d][k] = c.pos[3 * k + d];
        s_.vel[d][k] = c.vel[3 * k + d];
        s_.vel_old[d][k] = c.vel_old[3 * k + d];
      }
      s_.rho[k] = c.rho[k];
      s_.rho_old[k] = c.rho_old[k];
      s_.kind[k] = std::uint8_t(c.kind[k]);
      s_.body[k] = std::uint16_t(c.body[k]);
      s_.id[k] = std::uint32_t(k);
      if (passes_->multiphase) s_.phase[k] = scene_phase_[k];  // fixed per particle
    }
    clock_.t = c.time;
    clock_.steps = c.steps;
  }

  Diagnostics diagnostics() const override {
    Diagnostics g;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (!integrated(i)) continue;  // open boundaries: the fluid between the planes only
      const int ph = phase_of(i);
      const double m = passes_->multiphase ? prm_.phases[std::size_t(ph)].mass : prm_.mass;
      g.max_density_error = std::max(g.max_density_error, std::abs(s_.rho[i] / limits_.phase_rho0[ph] - 1.0));
      double v2 = 0;
      for (int d = 0; d < D; ++d) {
        v2 += double(s_.vel[d][i]) * s_.vel[d][i];
        g.momentum[d] += m * s_.vel[d][i];
      }
      g.kinetic_energy += 0.5 * m * v2;
      g.mass += m;
    }
    return g;
  }

  // The step's primitives (engine/step_algorithm.hpp holds their order).
  StepClock& clock() { return clock_; }
  bool open() const { return !s_.zone.empty(); }

  void evaluate_step_start(bool history) {
    sort_and_evaluate(history);
    if (open()) extrapolate_buffers();
  }
  void evaluate_mid_step() { sort_and_evaluate(); }
  void choose_step(double dt_cap) {
    chosen_ = choose_step_from_rates(dt_cap);
    refused_.reset();
  }
  std::optional<StepResult> known_failure() const {
    if (chosen_.failure) return chosen_;
    return std::nullopt;
  }
  StepOutcome outcome() const {
    StepOutcome o{chosen_, refused_.has_value()};
    if (refused_) o.result.failure = refused_;
    return o;
  }

  // Verlet (physics/integration.hpp): the new state into the alternate buffers, guarded.
  void verlet_update(bool euler) {
    ensure_alt();
    const VerletStep st = VerletStep::make(chosen_.dt, euler);
    const float rho0 = float(limits_.rho0);
    const PrescribedMotion* motions = motions_.data();
    const double t = clock_.t;
    guarded_update([&](const StepView<D>& v, int k, bool fluid) {
      return fluid ? verlet_fluid<D>(v, k, st) : verlet_wall<D>(v, k, st, motions, t, rho0);
    });
  }
  void accept_verlet() {
    for (int d = 0; d < D; ++d) {
      s_.pos[d].swap(pos_alt_[d]);
      s_.vel_old[d].swap(s_.vel[d]);   // old ← n
      s_.vel[d].swap(vel_alt_[d]);     // n ← n+1
    }
    s_.rho_old.swap(s_.rho);
    s_.rho.swap(rho_alt_);
  }

  // Symplectic (physics/integration.hpp): the predictor moves the state to n + ½ in place (the
  // start of the step kept in *_old), the corrector writes n + 1 into the alternate buffers.
  void symplectic_predict() {
    ensure_alt();
    const SymplecticStep st = SymplecticStep::make(chosen_.dt);
    const float rho0 = float(limits_.rho0);
    const PrescribedMotion* motions = motions_.data();
    const double t = clock_.t;
    const StepView<D> v = step_view();
    const std::ptrdiff_t n = std::ptrdiff_t(s_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const int k = int(i);
      keep_start_of_step<D>(v, k);
      const bool fluid = is_fluid(i);
      if (fluid && is_parked(v.zone_of(k))) continue;  // it stays where it is
      ParticleUpdate<D> u = fluid ? symplectic_predict_fluid<D>(v, k, st)
                                  : symplectic_predict_wall<D>(v, k, st, motions, t, rho0);
      write_update<D>(limits_, v.pos, v.vel, v.rho, k, u, v.pos_old);
    }
  }
  void symplectic_correct() {
    const SymplecticStep st = SymplecticStep::make(chosen_.dt);
    const float rho0 = float(limits_.rho0);
    const PrescribedMotion* motions = motions_.data();
    const double t = clock_.t;
    guarded_update([&](const StepView<D>& v, int k, bool fluid) {
      return fluid ? symplectic_correct_fluid<D>(v, k, st) : symplectic_correct_wall<D>(v, k, st, motions, t, rho0);
    });
  }
  void accept_symplectic() {
    for (int d = 0; d < D; ++d) {
      s_.pos[d].swap(pos_alt_[d]);
      s_.vel[d].swap(vel_alt_[d]);
    }
    s_.rho.swap(rho_alt_);
  }
  void restore_start_of_step() {
    for (int d = 0; d < D; ++d) {
      s_.pos[d].swap(s_.pos_old[d]);
      s_.vel[d].swap(s_.vel_old[d]);
    }
    s_.rho.swap(s_.rho_old);
  }

  // After a step of an open-boundary run: each active fluid particle's zone change, and a parked
  // particle of the same phase made an inlet particle at x - L for each that entered the domain
  // (the parked ones of this step's sort, taken in sorted order); the inlet particles' velocity
  // follows their phase's fluctuation from t0 to the clock's new time (inlet_fluctuation.hpp).
  // Serial: O(n) next to the interactions' O(n · neighbours).
  std::optional<GuardFailure> open_boundary_pass(double t0) {
    const std::size_t n = s_.size(), active = cells_.active();
    auto& free = free_slots_;
    for (auto& f : free) f.clear();
    for (std::size_t j = active; j < n; ++j) free[phase_of(j)].push_back(std::uint32_t(j));
    // Taken by slot, whatever the sort did: a run restored from a checkpoint recycles the same slots.
    for (auto& f : free) std::sort(f.begin(), f.end(), [&](std::uint32_t a, std::uint32_t b) { return s_.id[a] < s_.id[b]; });
    std::array<std::size_t, kMaxPhases> used{};
    std::optional<GuardFailure> failure;
    const InletGains gains = step_gains(fluctuation_, t0, clock_.t);
    for (std::size_t i = 0; i < active; ++i) {
      if (!is_fluid(i) || is_parked(s_.zone[i])) continue;
      const int ph = phase_of(i);
      if (!change_zone(planes_, s_.zone[i], s_.pos[0][i], s_.vel[0][i], gains.of[ph])) continue;
      if (used[ph] == free[ph].size()) {
        if (!failure) failure = guard::particle_budget(ph, free[ph].size());
        continue;
      }
      spawn_inlet_particle<D>(s_.pos, s_.vel, s_.vel_old, s_.rho, s_.rho_old, s_.zone, i, free[ph][used[ph]++],
                              planes_.length, gains.of[ph]);
    }
    return failure;
  }

 private:
  bool is_fluid(std::size_t i) const { return s_.kind[i] == std::uint8_t(ParticleKind::kFluid); }
  std::uint8_t zone(std::size_t i) const { return open() ? s_.zone[i] : std::uint8_t(Zone::kFluid); }
  bool integrated(std::size_t i) const { return moved_by_forces(s_, i); }

  // `history`: also carry the integrator's *_old arrays along (not needed where the step is
  // about to overwrite them: the Symplectic predictor).
  void sort_and_evaluate(bool history = true) {
    permuter_.apply(s_, cells_.sort_order(s_), history);
    cells_.compute_offsets(s_);
    passes_->evaluate(s_, cells_, gravity_, pressure_, der_);
  }

  // Δt from the derivatives just computed; the first failure found, if any, before any update.
  StepResult choose_step_from_rates(double dt_cap) {
    double max_f2 = 0, max_visc = 0;
    long bad = -1;
    const std::ptrdiff_t n = std::ptrdiff_t(s_.size());
#pragma omp parallel for reduction(max : max_f2, max_visc) schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      double f2 = 0;
      for (int d = 0; d < D; ++d) f2 += double(der_.acc[d][i]) * der_.acc[d][i];
      if (rates_integrated(is_fluid(i), zone(i)) && (!std::isfinite(f2) || !std::isfinite(der_.drho[i]))) {
#pragma omp atomic write
        bad = long(i);
      }
      if (integrated(i)) {
        max_f2 = std::max(max_f2, f2);
        max_visc = std::max(max_visc, double(der_.visc_max[i]));
      }
    }
    StepResult r;
    if (bad >= 0) {
      r.failure = guard::non_finite_rate(long(s_.id[bad]));
      return r;
    }
    return guard::step_from_reductions(cfg_, prm_, max_f2, max_visc, passes_->nu_max, dt_cap);
  }

  // The state and rates as the per-particle rules read them (engine/particle_step.hpp); taken
  // after each sort, which swaps the arrays.
  StepView<D> step_view() {
    StepView<D> v{};
    const bool shifting = passes_->shifting;
    for (int d = 0; d < D; ++d) {
      v.pos[d] = s_.pos[d].data();
      v.vel[d] = s_.vel[d].data();
      v.pos_old[d] = s_.pos_old[d].empty() ? nullptr : s_.pos_old[d].data();
      v.vel_old[d] = s_.vel_old[d].data();
      v.pos_new[d] = pos_alt_[d].data();
      v.vel_new[d] = vel_alt_[d].data();
      v.acc[d] = der_.acc[d].data();
      v.shift_dr[d] = shifting ? der_.shift_dr[d].data() : nullptr;
      v.shift_dv[d] = shifting ? der_.shift_dv[d].data() : nullptr;
    }
    v.rho = s_.rho.data();
    v.rho_old = s_.rho_old.data();
    v.rho_new = rho_alt_.data();
    v.body = s_.body.data();
    v.drho = der_.drho.data();
    v.shift_drho = shifting ? der_.shift_drho.data() : nullptr;
    v.zone = open() ? s_.zone.data() : nullptr;
    return v;
  }

  // The guard's first failure over a parallel loop: the lowest code wins (as on the GPU).
  struct GuardFinding {
    long index = -1;
    int code = kGuardOk;
    double value = 0;

    void offer(std::ptrdiff_t i, int code_i, double value_i) {
      if (!code_i) return;
#pragma omp critical(sph_guard)
      if (index < 0 || code_i < code) {
        index = long(i);
        code = code_i;
        value = value_i;
      }
    }
  };

  // The failure the guard found in a new state, in the user's words.
  std::optional<GuardFailure> failure_of(const GuardFinding& g) const {
    if (g.index < 0) return std::nullopt;
    const long pid = long(s_.id[g.index]);
    if (g.code == kGuardNonFinite) return guard::non_finite_state(pid);
    if (g.code == kGuardDensity) return guard::density_error(pid, g.value, cfg_.max_density_error);
    return guard::left_domain(pid, g.value);
  }

  // Every particle's new state by `rule(view, index, fluid)` into the alternate buffers, each
  // fluid one guarded; the guard's first failure, if any, is the step's refusal. The view is
  // taken here, after any sort of the step (which swaps the arrays).
  template <class Rule>
  void guarded_update(const Rule& rule) {
    const StepView<D> v = step_view();
    GuardFinding found;
    const std::ptrdiff_t n = std::ptrdiff_t(s_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const int k = int(i);
      const bool fluid = is_fluid(i);
      ParticleUpdate<D> u = rule(v, k, fluid);
      write_update<D>(limits_, v.pos_new, v.vel_new, v.rho_new, k, u, v.pos);
      double value = 0;
      if (fluid) found.offer(i, guard_code<D>(v, limits_, k, u, phase_of(std::size_t(i)), value), value);
    }
    refused_ = failure_of(found);
  }

  void ensure_alt() {
    const std::size_t n = s_.size();
    for (int d = 0; d < D; ++d) {
      pos_alt_[d].resize(n);
      vel_alt_[d].resize(n);
    }
    rho_alt_.resize(n);
  }

  int phase_of(std::size_t i) const { return passes_->multiphase ? s_.phase[i] : 0; }

  void extrapolate_buffers() { passes_->extrapolate_buffers(s_, cells_, planes_, outlet_); }

  SimulationConfig cfg_;
  ResolvedParams prm_;
  std::unique_ptr<const CpuPasses<D>> passes_;
  std::array<float, D> gravity_{};
  ParticleStore<D> s_;
  ParticlePermuter<D> permuter_;
  CellList<D> cells_;
  Derivatives<D> der_;
  std::vector<float> pressure_;
  std::array<std::vector<double>, D> pos_alt_;
  std::array<std::vector<float>, D> vel_alt_;
  std::vector<float> rho_alt_;
  std::vector<PrescribedMotion> motions_;
  std::vector<std::uint8_t> scene_phase_;  // two phases: each particle's, in initial-scene order
  StateLimits<D> limits_{};
  OpenBoundaryPlanes planes_{};
  OutletPressure outlet_{};
  InletFluctuation fluctuation_{};
  std::array<std::vector<std::uint32_t>, kMaxPhases> free_slots_;  // open_boundary_pass's scratch
  StepClock clock_;
  StepResult chosen_;                      // the step's Δt choice
  std::optional<GuardFailure> refused_;    // the guard's verdict on the step's new state
};

extern template class CpuSolver<2>;
extern template class CpuSolver<3>;

}  // namespace sph::cpu
