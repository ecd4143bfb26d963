#pragma once
// The CUDA backend's solver for one combination of features: the data stays on the device
// between steps; frames and diagnostics come back only when asked for.
#include <cub/device/device_radix_sort.cuh>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "device_array.cuh"
#include "engine/step_algorithm.hpp"
#include "integrator_kernels.cuh"
#include "kernels.cuh"
#include "open_boundary_kernels.cuh"
#include "step_records.cuh"
#include "sph/engine/cell_list.hpp"
#include "sph/engine/guard.hpp"
#include "sph/model/particles.hpp"
#include "sph/engine/solver.hpp"
#include "sph/engine/pair_params.hpp"

namespace sph::cuda {

template <class F>
class CudaSolver final : public Solver {
  static constexpr int D = F::dim;

 public:
  CudaSolver(const SimulationConfig& cfg, const ResolvedParams& prm, const InitialParticles& scene, int device)
      : cfg_(cfg), prm_(prm), pair_(make_pair_params<F>(cfg, prm)),
        eos_(float(cfg.rho0), float(prm.c0), float(cfg.gamma)), device_index_(device) {
    check(cudaSetDevice(device), "cudaSetDevice");
    cudaDeviceProp p{};
    check(cudaGetDeviceProperties(&p, device), "cudaGetDeviceProperties");
    device_name_ = "cuda:" + std::to_string(device) + " (" + p.name + ")";
    n_ = int(scene.size());
    if constexpr (F::multiphase) {
      if (scene.phase.size() != scene.size()) throw std::invalid_argument("a two-phase solver needs each particle's phase");
      scene_phase_ = scene.phase;
    }
    // Species-major order, as the kernels assume: boundary, then each phase.
    const std::vector<std::uint8_t> species = species_of(scene.kind);
    std::vector<std::uint32_t> order = species_order(species);
    nb_ = int(scene.count(std::uint8_t(ParticleKind::kBoundary)));
    phase1_begin_ = n_;
    if constexpr (F::multiphase) phase1_begin_ = n_ - int(std::count(species.begin(), species.end(), std::uint8_t(2)));
    std::vector<double> hp(n_);
    std::vector<float> hf(n_);
    for (int d = 0; d < D; ++d) {
      for (int i = 0; i < n_; ++i) hp[i] = scene.pos[order[i]][d];
      pos_[d].upload(hp);
      for (int i = 0; i < n_; ++i) hf[i] = float(scene.vel[order[i]][d]);
      vel_[d].upload(hf);
      vel_old_[d].upload(hf);
      gravity_[d] = float(cfg.gravity[d]);
    }
    for (int i = 0; i < n_; ++i) hf[i] = scene.rho[order[i]];
    rho_.upload(hf);
    rho_old_.upload(hf);
    std::vector<std::uint8_t> hk(n_);
    std::vector<std::uint16_t> hb(n_);
    std::vector<std::uint32_t> hid(n_);
    for (int i = 0; i < n_; ++i) {
      hk[i] = species[order[i]];
      hb[i] = scene.body[order[i]];
      hid[i] = order[i];
    }
    kind_.upload(hk);
    body_.upload(hb);
    id_.upload(hid);
    if (cfg.open_boundary.enabled) {
      if (scene.zone.size() != scene.size()) throw std::invalid_argument("an open-boundary solver needs each particle's zone");
      std::vector<std::uint8_t> hz(n_);
      for (int i = 0; i < n_; ++i) hz[i] = scene.zone[order[i]];
      zone_.upload(hz);
      u8buf_.resize(n_);
      claimed_.resize(kSpecies<F>);
      planes_ = open_boundary_planes(cfg, prm.h);
      outlet_ = make_outlet_pressure(cfg);
      fluctuation_ = make_inlet_fluctuation(cfg);
    }
    if (cfg.integrator == IntegratorType::kSymplectic)
      for (int d = 0; d < D; ++d) pos_old_[d].copy_from(pos_[d]);

    std::vector<PrescribedMotion> hm = make_motions(scene);
    for (const PrescribedMotion& m : hm) {
      double v2 = 0;
      for (int d = 0; d < D; ++d) v2 += m.velocity[d] * m.velocity[d];
      body_speed_max_ = std::max(body_speed_max_, std::sqrt(v2));
    }
    if (hm.empty()) hm.push_back({});  // a valid pointer for the kernels
    motions_.upload(hm);

    limits_ = make_state_limits<D>(cfg, prm);
    const double skin = neighbour_skin<D>(open(), limits_, prm.h, n_, cfg.neighbour_skin);
    const CellGrid<D> cg = CellGrid<D>::make(limits_, 2.0 * prm.h + skin);  // 2h: the CPU's cells
    for (int d = 0; d < D; ++d) {
      grid_.origin[d] = cg.origin[d];
      grid_.cell_size[d] = cg.cell_size[d];
      grid_.n[d] = cg.n[d];
      grid_.periodic[d] = cg.periodic[d];
    }
    grid_.cells = int(cg.num_cells());
    grid_.stride = grid_.cells + (open() ? 1 : 0);
    if (double(kSpecies<F>) * double(grid_.stride) + 1 > 4.0e9)
      throw std::runtime_error("the domain has too many cells for 32-bit keys");

    nkeys_ = std::uint32_t(kSpecies<F>) * std::uint32_t(grid_.stride);
    begin_.resize(nkeys_ + 1);
    keys_.resize(n_);
    keys_sorted_.resize(n_);
    idx_.resize(n_);
    perm_.resize(n_);
    near_.resize(n_);
    state_.resize(n_);
    rho_new_.resize(n_);
    drho_.resize(n_);
    visc_max_.resize(n_);
    for (int d = 0; d < D; ++d) {
      cell_[d].resize(n_);
      acc_[d].resize(n_);
      pos_new_[d].resize(n_);
      vel_new_[d].resize(n_);
      if (F::laminar) wall_vel_[d].resize(n_);
      if (F::shifting) {
        shift_dr_[d].resize(n_);
        shift_dv_[d].resize(n_);
      }
    }
    if (F::shifting) shift_drho_.resize(n_);
    if (F::surface_tension) tension_.resize(n_);
    if (F::sps) tau_.resize(n_);
    sort_bits_ = 1;
    while ((1ull << sort_bits_) < nkeys_) ++sort_bits_;
    std::size_t temp = 0;
    check(cub::DeviceRadixSort::SortPairs(nullptr, temp, keys_.data(), keys_sorted_.data(), idx_.data(), perm_.data(), n_, 0,
                                          sort_bits_),
          "sort size");
    sort_temp_.resize(std::max<std::size_t>(temp, 1));
    lists_.init(skin, 2.0 * prm.h, cfg.dp, n_);
    records_.init();
    dt_rule_ = guard::dt_rule(cfg_, prm_, max_kinematic_viscosity<F>(cfg));
    diag_.resize(1);
    dbuf_.resize(n_);
    fbuf_.resize(n_);
    u16buf_.resize(n_);
    u32buf_.resize(n_);
  }

  double time() const override { return clock_.t; }
  std::string neighbour_search() const override {
    return lists_.on() ? lists_.describe(prm_.h, clock_.steps) : Solver::neighbour_search();
  }
  long steps() const override { return clock_.steps; }
  std::string device() const override { return device_name_; }

  StepResult step(double dt_cap) override { return take_step(*this, cfg_, dt_cap); }

  Frame frame() const override {
    Frame f;
    f.time = clock_.t;
    f.n = std::size_t(n_);
    std::vector<std::uint32_t> id;
    id_.download(id);
    f.pos.assign(3 * f.n, 0.0);
    f.vel.assign(3 * f.n, 0.f);
    f.rho.resize(f.n);
    f.pressure.resize(f.n);
    f.kind.resize(f.n);
    std::vector<double> hp;
    std::vector<float> hf;
    for (int d = 0; d < D; ++d) {
      pos_[d].download(hp);
      vel_[d].download(hf);
      for (int i = 0; i < n_; ++i) {
        f.pos[3 * id[i] + d] = hp[i];
        f.vel[3 * id[i] + d] = hf[i];
      }
    }
    rho_.download(hf);
    std::vector<std::uint8_t> hz;
    if (open()) zone_.download(hz);
    if constexpr (F::multiphase) f.phase.resize(f.n);
    for (int i = 0; i < n_; ++i) {
      const bool fluid = i >= nb_;
      f.rho[id[i]] = hf[i];
      f.kind[id[i]] = frame_type(fluid, open() ? hz[i] : std::uint8_t(Zone::kFluid));
      if constexpr (F::multiphase) {
        const int ph = fluid ? (i >= phase1_begin_ ? 1 : 0) : cfg_.multiphase.boundary_phase;
        f.phase[id[i]] = ph;
        f.pressure[id[i]] = frame_pressure(pair_, hf[i], fluid, ph);
      } else {
        f.pressure[id[i]] = eos_.pressure(hf[i]);
      }
    }
    if (open()) drop_parked(f);
    return f;
  }

  Diagnostics diagnostics() const override {
    check(cudaMemsetAsync(diag_.data(), 0, sizeof(DiagnosticsSums)), "diag reset");
    VelocityView<D> vv;
    for (int d = 0; d < D; ++d) vv.vel[d] = vel_[d].data();
    vv.rho = rho_.data();
    vv.zone = open() ? zone_.data() : nullptr;
    const double m0 = F::multiphase ? prm_.phases[0].mass : prm_.mass;
    const double m1 = F::multiphase ? prm_.phases[1].mass : prm_.mass;
    diagnostics_kernel<D><<<264, kBlock>>>(vv, nb_, phase1_begin_, n_, m0, m1, float(limits_.phase_rho0[0]),
                                           float(limits_.phase_rho0[1]), diag_.data());
    DiagnosticsSums s{};
    check(cudaMemcpy(&s, diag_.data(), sizeof s, cudaMemcpyDeviceToHost), "diagnostics");
    Diagnostics g;
    g.kinetic_energy = s.kinetic;
    for (int d = 0; d < D; ++d) g.momentum[d] = s.momentum[d];
    g.mass = s.mass;
    g.max_density_error = float_of_bits(s.max_density_error_bits);
    return g;
  }

  Checkpoint checkpoint() const override {
    Checkpoint c;
    c.time = clock_.t;
    c.steps = clock_.steps;
    c.n = std::size_t(n_);
    std::vector<std::uint32_t> id;
    id_.download(id);
    c.pos.assign(3 * c.n, 0.0);
    c.vel.assign(3 * c.n, 0.f);
    c.vel_old.assign(3 * c.n, 0.f);
    c.rho.resize(c.n);
    c.rho_old.resize(c.n);
    c.kind.resize(c.n);
    c.body.resize(c.n);
    std::vector<double> hp;
    std::vector<float> hf, hg;
    for (int d = 0; d < D; ++d) {
      pos_[d].download(hp);
      vel_[d].download(hf);
      vel_old_[d].download(hg);
      for (int i = 0; i < n_; ++i) {
        c.pos[3 * id[i] + d] = hp[i];
        c.vel[3 * id[i] + d] = hf[i];
        c.vel_old[3 * id[i] + d] = hg[i];
      }
    }
    rho_.download(hf);
    rho_old_.download(hg);
    std::vector<std::uint8_t> hk;
    std::vector<std::uint16_t> hb;
    kind_.download(hk);
    body_.download(hb);
    std::vector<std::uint8_t> hz;
    if (open()) {
      zone_.download(hz);
      c.zone.resize(c.n);
    }
    for (int i = 0; i < n_; ++i) {
      if (open()) c.zone[id[i]] = hz[i];
      c.rho[id[i]] = hf[i];
      c.rho_old[id[i]] = hg[i];
      c.kind[id[i]] = hk[i] == 0 ? std::int32_t(ParticleKind::kBoundary) : std::int32_t(ParticleKind::kFluid);
      c.body[id[i]] = hb[i];
    }
    return c;
  }

  void restore(const Checkpoint& c) override {
    lists_.invalidate();
    packed_ = false;
    if (c.n != std::size_t(n_))
      throw std::invalid_argument("the checkpoint holds " + std::to_string(c.n) + " particles, the case " +
                                  std::to_string(n_));
    // Species-major order again: boundary particles first, then each phase.
    std::vector<std::uint8_t> kind(c.n);
    for (std::size_t i = 0; i < c.n; ++i) kind[i] = std::uint8_t(c.kind[i]);
    const std::vector<std::uint8_t> species = species_of(kind);
    if (std::count(species.begin(), species.end(), std::uint8_t(0)) != nb_)
      throw std::invalid_argument("the checkpoint's boundary particles differ from the case's");
    std::vector<std::uint32_t> order = species_order(species);
    std::vector<double> hp(n_);
    std::vector<float> hf(n_);
    for (int d = 0; d < D; ++d) {
      for (int i = 0; i < n_; ++i) hp[i] = c.pos[3 * order[i] + d];
      pos_[d].upload(hp);
      for (int i = 0; i < n_; ++i) hf[i] = c.vel[3 * order[i] + d];
      vel_[d].upload(hf);
      for (int i = 0; i < n_; ++i) hf[i] = c.vel_old[3 * order[i] + d];
      vel_old_[d].upload(hf);
    }
    for (int i = 0; i < n_; ++i) hf[i] = c.rho[order[i]];
    rho_.upload(hf);
    for (int i = 0; i < n_; ++i) hf[i] = c.rho_old[order[i]];
    rho_old_.upload(hf);
    std::vector<std::uint16_t> hb(n_);
    for (int i = 0; i < n_; ++i) hb[i] = std::uint16_t(c.body[order[i]]);
    body_.upload(hb);
    id_.upload(order);
    if (open()) {
      if (c.zone.size() != c.n)
        throw std::invalid_argument("the checkpoint has no open-boundary zones, the case has open boundaries");
      std::vector<std::uint8_t> hz(n_);
      for (int i = 0; i < n_; ++i) hz[i] = c.zone[order[i]];
      zone_.upload(hz);
    }
    clock_.t = c.time;
    clock_.steps = c.steps;
  }

  ForceSnapshot forces() override {
    lists_.invalidate();  // built afresh, so a forces check sees the lists (or cells) of this state
    sort_and_evaluate();
    ForceSnapshot f;
    f.n = std::size_t(n_);
    std::vector<std::uint32_t> id;
    id_.download(id);
    f.acc.assign(3 * f.n, 0.f);
    f.drho.resize(f.n);
    std::vector<float> h;
    for (int d = 0; d < D; ++d) {
      acc_[d].download(h);
      for (int i = 0; i < n_; ++i) f.acc[3 * id[i] + d] = h[i];
    }
    drho_.download(h);
    for (int i = 0; i < n_; ++i) f.drho[id[i]] = h[i];
    if constexpr (F::shifting) {
      f.shift.assign(3 * f.n, 0.f);
      for (int d = 0; d < D; ++d) {
        shift_dr_[d].download(h);
        for (int i = nb_; i < n_; ++i) f.shift[3 * id[i] + d] = h[i];
      }
    }
    return f;
  }

  // The step's primitives (engine/step_algorithm.hpp holds their order). Δt is chosen on the
  // device and the integrator runs right behind it; the host waits once a step, for the records
  // of the whole step (outcome), except where the Symplectic predictor needs Δt on the host first.
  StepClock& clock() { return clock_; }
  bool open() const { return cfg_.open_boundary.enabled; }

  void evaluate_step_start(bool history) {
    records_.reset();
    sort_and_evaluate(history, 0, true);
    extrapolate();
  }
  void choose_step(double dt_cap) {
    choose_step_on_device<<<1, 1>>>(records_.reduction(), dt_rule_, dt_cap, records_.choice());
    half_move_ = 0;
  }
  // With the lists, the Symplectic mid-step search needs the predictor's move bound: every
  // particle moves by at most ½Δt·max|v| (a body by its speed over the half step).
  std::optional<StepResult> known_failure() {
    if (cfg_.integrator != IntegratorType::kSymplectic || !lists_.on()) return std::nullopt;
    const StepResult r = step_from(records_.read());
    if (r.failure) return r;
    half_move_ = 0.5 * r.dt * speed_max_;
    return std::nullopt;
  }
  void evaluate_mid_step() { sorted_mid_step_ = sort_and_evaluate(true, half_move_); }

  void verlet_update(bool euler) {
    const PairPacker<F> pk = packer(false);
    verlet_update_kernel<F><<<blocks_for(n_), kBlock>>>(step_view(), limits_, motions_.data(), nb_, n_,
                                                         phase1_begin_, clock_.t, records_.choice(), euler,
                                                         records_.guard(), pk);
    packed_ = pk.on();
  }
  void symplectic_predict() {
    const PairPacker<F> pk = packer(false);
    symplectic_predict_kernel<F><<<blocks_for(n_), kBlock>>>(step_view(), limits_, motions_.data(), nb_, n_,
                                                              clock_.t, records_.choice(), pk);
    packed_ = pk.on();
  }
  void symplectic_correct() {
    const PairPacker<F> pk = packer(false);
    symplectic_correct_kernel<F><<<blocks_for(n_), kBlock>>>(step_view(), limits_, motions_.data(), nb_, n_,
                                                              phase1_begin_, clock_.t, records_.choice(),
                                                              records_.guard(), pk);
    packed_ = pk.on();
  }

  // A refused Δt: the update kernels skipped, the state is n's. A refused state: its largest move
  // is not kept.
  StepOutcome outcome() {
    const StepRecords h = records_.read();
    StepOutcome o{step_from(h)};
    if (o.result.failure) return o;
    if (auto f = guard_failure(h.guard, step_move_)) {
      o.result.failure = f;
      o.state_refused = true;
    }
    return o;
  }
  void accept_verlet() {
    lists_.add_move(step_move_);
    for (int d = 0; d < D; ++d) {
      pos_[d].swap(pos_new_[d]);
      vel_old_[d].swap(vel_[d]);
      vel_[d].swap(vel_new_[d]);
    }
    rho_old_.swap(rho_);
    rho_.swap(rho_new_);
  }
  void accept_symplectic() {
    // step_move runs from state n; lists built at n + ½ are at most half_move from it.
    if (sorted_mid_step_) lists_.set_move(half_move_ + step_move_);
    else lists_.add_move(step_move_);
    for (int d = 0; d < D; ++d) {
      pos_[d].swap(pos_new_[d]);
      vel_[d].swap(vel_new_[d]);
    }
    rho_.swap(rho_new_);
  }
  void restore_start_of_step() {
    for (int d = 0; d < D; ++d) {
      pos_[d].swap(pos_old_[d]);
      vel_[d].swap(vel_old_[d]);
    }
    rho_.swap(rho_old_);
  }

  // Open boundaries, after a step from t0: zone changes, the inlet's new particles and the
  // inlet's fluctuation from t0 to the clock's new time (inlet_fluctuation.hpp).
  std::optional<GuardFailure> open_boundary_pass(double t0) {
    if (n_ == nb_) return std::nullopt;
    records_.reset_guard();
    check(cudaMemsetAsync(claimed_.data(), 0, sizeof(unsigned int) * kSpecies<F>), "claims reset");
    const InletGains gains = step_gains(fluctuation_, t0, clock_.t);
    open_boundary_kernel<F><<<blocks_for(n_ - nb_), kBlock>>>(buffer_view(), planes_, gains, grid_.cells, grid_.stride,
                                                              nb_, n_, claimed_.data(), records_.guard());
    const GuardRecord g = records_.read_guard();
    if (g.code == kGuardBudget) return guard::particle_budget(g.particle, std::size_t(g.value));
    return std::nullopt;
  }

 private:
  // The sort species of each particle of a scene (boundary 0, fluid 1 + phase), in scene order.
  std::vector<std::uint8_t> species_of(const std::vector<std::uint8_t>& kind) const {
    std::vector<std::uint8_t> sp(kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) {
      const bool fluid = kind[i] == std::uint8_t(ParticleKind::kFluid);
      sp[i] = !fluid ? 0 : std::uint8_t(1 + (F::multiphase ? scene_phase_[i] : 0));
    }
    return sp;
  }
  static std::vector<std::uint32_t> species_order(const std::vector<std::uint8_t>& species) {
    std::vector<std::uint32_t> order;
    for (int k = 0; k < kSpecies<F>; ++k)
      for (std::size_t i = 0; i < species.size(); ++i)
        if (species[i] == k) order.push_back(std::uint32_t(i));
    return order;
  }

  template <class T>
  void permute(DeviceArray<T>& a, DeviceArray<T>& buf) {
    if (a.empty()) return;
    gather<T><<<blocks_for(n_), kBlock>>>(perm_.data(), a.data(), buf.data(), n_);
    a.swap(buf);
  }

  // `history`: also carry the integrator's *_old arrays along (not needed where the step is
  // about to overwrite them: the Symplectic predictor). `ahead`: how far, at most, any particle
  // has moved since the state the lists' bound refers to (the Symplectic predictor's half step). With
  // lists, the particles are sorted and the lists built only when some particle may have moved
  // skin/2 since the last build (two particles then approach by at most the skin, so every pair
  // inside 2h is still listed); otherwise the passes walk the lists of the last build, from the
  // cells of that build. `reduce`: the passes reduce the rates into the step's records, for Δt
  // (the step's first evaluation). Returns whether it sorted.
  bool sort_and_evaluate(bool history = true, double ahead = 0, bool reduce = false) {
    const bool rebuild = !lists_.on() || lists_.stale(ahead);
    StateView<D> sv = state_view();
    if (rebuild) {
      compute_keys<D><<<blocks_for(n_), kBlock>>>(grid_, sv, kind_.data(), open() ? zone_.data() : nullptr, n_,
                                                  keys_.data(), idx_.data());
      std::size_t temp = sort_temp_.size();
      check(cub::DeviceRadixSort::SortPairs(sort_temp_.data(), temp, keys_.data(), keys_sorted_.data(), idx_.data(),
                                            perm_.data(), n_, 0, sort_bits_),
            "sort");
      for (int d = 0; d < D; ++d) {
        permute(pos_[d], dbuf_);
        permute(vel_[d], fbuf_);
        if (history) {
          permute(vel_old_[d], fbuf_);
          if (!pos_old_[d].empty()) permute(pos_old_[d], dbuf_);
        }
      }
      permute(rho_, fbuf_);
      if (history) permute(rho_old_, fbuf_);
      permute(body_, u16buf_);
      permute(id_, u32buf_);
      permute(zone_, u8buf_);
      // kind needs no permutation: species-major order keeps every species in its index range.
      cell_begin<<<blocks_for(long(nkeys_) + 1), kBlock>>>(keys_sorted_.data(), n_, nkeys_, begin_.data());
    }
    sv = state_view();  // the sort swapped the arrays
    if (rebuild || !packed_) {
      offsets_and_pressure<F><<<blocks_for(n_), kBlock>>>(packer(true), sv, n_, rebuild);
      packed_ = true;
    }
    if (rebuild && lists_.on()) lists_.build(grid_, sv, nb_);
    const NeighbourListView lv = lists_.view();
    const DerivView<D> dv = deriv_view();
    const float support2 = float(4.0 * prm_.h * prm_.h);
    const RateReduction red{reduce ? records_.reduction() : nullptr,
                            lists_.on() && cfg_.integrator == IntegratorType::kSymplectic};
    if (nb_ > 0) boundary_pass<F><<<blocks_for(nb_), kBlock>>>(grid_, sv, lv, pair_, nb_, support2, dv, red);
    if constexpr (F::prepass) {
      if (n_ > nb_) prepass<F><<<blocks_for(n_ - nb_), kBlock>>>(grid_, sv, pair_, nb_, n_, support2, dv);
    }
    Vec<D> g;
    for (int d = 0; d < D; ++d) g[d] = gravity_[d];
    if (n_ > nb_) fluid_pass<F><<<blocks_for(n_ - nb_), kBlock>>>(grid_, sv, lv, pair_, g, nb_, n_, support2, dv, red);
    check(cudaGetLastError(), "interaction kernels");
    return rebuild;
  }

  StateView<D> state_view() {
    StateView<D> v;
    for (int d = 0; d < D; ++d) {
      v.pos[d] = pos_[d].data();
      v.vel[d] = vel_[d].data();
      v.cell[d] = cell_[d].data();
    }
    v.rho = rho_.data();
    v.near = near_.data();
    v.state = state_.data();
    v.begin = begin_.data();
    v.phase1_begin = phase1_begin_;
    v.zone = open() ? zone_.data() : nullptr;
    return v;
  }
  DerivView<D> deriv_view() {
    DerivView<D> v;
    for (int d = 0; d < D; ++d) {
      v.acc[d] = acc_[d].data();
      v.wall_vel[d] = F::laminar ? wall_vel_[d].data() : nullptr;
    }
    v.drho = drho_.data();
    v.visc_max = visc_max_.data();
    for (int d = 0; d < D; ++d) {
      v.shift_dr[d] = F::shifting ? shift_dr_[d].data() : nullptr;
      v.shift_dv[d] = F::shifting ? shift_dv_[d].data() : nullptr;
    }
    v.shift_drho = F::shifting ? shift_drho_.data() : nullptr;
    v.tension = F::surface_tension ? tension_.data() : nullptr;
    v.tau = F::sps ? tau_.data() : nullptr;
    return v;
  }
  // The state and rates as the per-particle rules read them (engine/particle_step.hpp).
  StepView<D> step_view() {
    StepView<D> v{};
    for (int d = 0; d < D; ++d) {
      v.pos[d] = pos_[d].data();
      v.vel[d] = vel_[d].data();
      v.pos_old[d] = pos_old_[d].empty() ? nullptr : pos_old_[d].data();
      v.vel_old[d] = vel_old_[d].data();
      v.pos_new[d] = pos_new_[d].data();
      v.vel_new[d] = vel_new_[d].data();
      v.acc[d] = acc_[d].data();
      v.shift_dr[d] = F::shifting ? shift_dr_[d].data() : nullptr;
      v.shift_dv[d] = F::shifting ? shift_dv_[d].data() : nullptr;
    }
    v.rho = rho_.data();
    v.rho_old = rho_old_.data();
    v.rho_new = rho_new_.data();
    v.body = body_.data();
    v.drho = drho_.data();
    v.shift_drho = F::shifting ? shift_drho_.data() : nullptr;
    v.zone = open() ? zone_.data() : nullptr;
    return v;
  }

  BufferView<D> buffer_view() {
    BufferView<D> v;
    for (int d = 0; d < D; ++d) {
      v.pos[d] = pos_[d].data();
      v.vel[d] = vel_[d].data();
      v.vel_old[d] = vel_old_[d].data();
    }
    v.rho = rho_.data();
    v.rho_old = rho_old_.data();
    v.zone = zone_.data();
    v.near = near_.data();
    v.state = state_.data();
    v.begin = begin_.data();
    v.phase1_begin = phase1_begin_;
    return v;
  }

  // Open boundaries, after the step's first sort and force evaluation.
  void extrapolate() {
    if (!open() || n_ == nb_) return;
    const float support2 = float(4.0 * prm_.h * prm_.h);
    extrapolate_buffers<F><<<blocks_for(n_ - nb_), kBlock>>>(grid_, buffer_view(), pair_, eos_, planes_, outlet_, nb_, n_,
                                                             support2);
  }

  // The packing of the state for the passes (PairPacker). `always`: for offsets_and_pressure;
  // otherwise for an integrator, which packs only where a step may skip that kernel: with the
  // lists on, and no open boundaries (whose zone changes and recycling move particles after it).
  PairPacker<F> packer(bool always) {
    PairPacker<F> p{grid_, {}, nullptr, nullptr, eos_, pair_, nb_, phase1_begin_};
    for (int d = 0; d < D; ++d) p.cell[d] = cell_[d].data();
    if (always || (lists_.on() && !open())) {
      p.near = near_.data();
      p.state = state_.data();
    }
    return p;
  }

  // The step the device chose, from its records read back.
  StepResult step_from(const StepRecords& h) {
    if (h.red.non_finite) {
      StepResult res;
      res.failure = guard::non_finite_rate(long(particle_id(h.red.non_finite - 1)));
      return res;
    }
    speed_max_ = std::max(std::sqrt(double(float_of_bits(h.red.max_v2_bits))), body_speed_max_);
    return guard::step_result(dt_rule_, {h.choice.dt, DtLimit(h.choice.limit), h.choice.failure == kChoiceFloor});
  }

  std::uint32_t particle_id(int sorted_index) const {
    std::uint32_t id = 0;
    check(cudaMemcpy(&id, id_.data() + sorted_index, sizeof id, cudaMemcpyDeviceToHost), "id");
    return id;
  }

  // Also gives the step's largest move, for the lists' skin.
  std::optional<GuardFailure> guard_failure(const GuardRecord& g, double& step_move) {
    step_move = std::sqrt(double(float_of_bits(g.max_move2_bits)));
    if (g.code == 0) return std::nullopt;
    lists_.invalidate();
    packed_ = false;
    const long pid = long(particle_id(g.particle));
    if (g.code == kGuardNonFinite) return guard::non_finite_state(pid);
    if (g.code == kGuardDensity) return guard::density_error(pid, g.value, cfg_.max_density_error);
    return guard::left_domain(pid, g.value);
  }

  SimulationConfig cfg_;
  ResolvedParams prm_;
  PairParams<F> pair_;
  TaitEos eos_;
  int device_index_;
  std::string device_name_;
  int n_ = 0, nb_ = 0;
  int phase1_begin_ = 0;                   // first sorted index of phase 1 (n_ with one phase)
  std::vector<std::uint8_t> scene_phase_;  // two phases: each particle's, in scene order
  std::uint32_t nkeys_ = 0;
  int sort_bits_ = 1;
  std::array<float, D> gravity_{};
  DeviceGrid<D> grid_{};
  OpenBoundaryPlanes planes_{};
  OutletPressure outlet_{};
  InletFluctuation fluctuation_{};
  StateLimits<D> limits_{};
  StepClock clock_;
  NeighbourLists<F> lists_;
  // Whether near_ and state_ hold the current state (packed by offsets_and_pressure or by the
  // integrator), so that a step that does not sort skips offsets_and_pressure.
  bool packed_ = false;
  // What bounds the Symplectic predictor's move for the lists: max |v| of the last reduced state
  // (Symplectic with lists only), bodies' speeds included, and the fastest prescribed motion.
  double speed_max_ = 0;
  double body_speed_max_ = 0;
  // The step in progress: the predictor's move bound, whether the mid-step evaluation sorted, and
  // the step's largest move (the lists' skin).
  double half_move_ = 0, step_move_ = 0;
  bool sorted_mid_step_ = false;

  std::array<DeviceArray<double>, D> pos_, pos_old_, pos_new_;
  std::array<DeviceArray<float>, D> vel_, vel_old_, vel_new_, acc_, wall_vel_, shift_dr_, shift_dv_;
  DeviceArray<float> shift_drho_;
  DeviceArray<SymTensor<D>> tension_, tau_;
  std::array<DeviceArray<int>, D> cell_;
  DeviceArray<float> rho_, rho_old_, rho_new_, drho_, visc_max_;
  DeviceArray<float4> near_, state_;
  DeviceArray<std::uint8_t> kind_, zone_, u8buf_;
  DeviceArray<unsigned int> claimed_;
  DeviceArray<std::uint16_t> body_, u16buf_;
  DeviceArray<std::uint32_t> id_, u32buf_, keys_, keys_sorted_, idx_, perm_, begin_;
  DeviceArray<double> dbuf_;
  DeviceArray<float> fbuf_;
  DeviceArray<unsigned char> sort_temp_;
  DeviceArray<PrescribedMotion> motions_;
  StepRecordStore records_;
  DtRule dt_rule_{};
  mutable DeviceArray<DiagnosticsSums> diag_;
};

}  // namespace sph::cuda
