#pragma once
// The time step, written once for every backend (private to core/): the order of the sort and
// force evaluations, the Δt choice, the integrator's update, the guard's verdict, the rollback, the
// advance of the clock and the open boundaries' pass. A backend (cpu/cpu_solver.hpp,
// cuda/cuda_solver.cuh) supplies the primitives over its own storage and loops; where the GPU
// differs (Δt chosen on the device and read back once a step, neighbour lists kept between sorts)
// it does so inside those primitives, not in a second copy of the step.
//
// A backend B offers:
//   evaluate_step_start(bool history)  sort, rates at n (history: carry the *_old arrays along);
//                                      with open boundaries the buffers extrapolated
//   choose_step(double dt_cap)         Δt from those rates (the GPU on the device, not read yet)
//   known_failure()                    a failure of the Δt choice the host already knows (the CPU
//                                      always knows; the GPU where it had to read the choice)
//   verlet_update(bool euler)          the Verlet state at n + 1 into *_new, guarded
//   symplectic_predict()               *_old ← n, state ← n + ½ in place
//   evaluate_mid_step()                sort, rates at n + ½
//   symplectic_correct()               the state at n + 1 into *_new, guarded
//   outcome()                          the StepOutcome
//   accept_verlet(), accept_symplectic()   *_new swapped in
//   restore_start_of_step()            the Symplectic state back to n (a state the guard refused)
//   open_boundary_pass(double t0)      zone changes and the inlet's new particles after a step
//   clock(), open()
#include <optional>

#include "sph/engine/solver.hpp"
#include "sph/model/config.hpp"

namespace sph {

// A run's time and step count.
struct StepClock {
  double t = 0;
  long steps = 0;
};

// How a step ended: the step taken (Δt, its limit) and the first failure found.
struct StepOutcome {
  StepResult result;
  bool state_refused = false;  // the guard refused the new state (else a failure is the Δt choice's: nothing moved)
};

// Verlet (physics/integration.hpp): every N_s-th step (the case's corrector steps) is an Euler step.
inline bool verlet_euler_step(const SimulationConfig& cfg, long steps_done) {
  return cfg.verlet_corrector_steps > 0 && (steps_done + 1) % cfg.verlet_corrector_steps == 0;
}

// What follows an accepted step: the clock advances, then the open boundaries' pass (whose
// failure, the inlet out of particles, is the step's).
template <class B>
StepResult after_accepted_step(B& b, StepResult r) {
  StepClock& c = b.clock();
  const double t0 = c.t;
  c.t += r.dt;
  ++c.steps;
  if (b.open()) r.failure = b.open_boundary_pass(t0);
  return r;
}

// Verlet writes only *_new: a refused step leaves the state at n.
template <class B>
StepResult verlet_step(B& b, const SimulationConfig& cfg, double dt_cap) {
  b.evaluate_step_start(true);
  b.choose_step(dt_cap);
  if (std::optional<StepResult> known = b.known_failure()) return *known;
  b.verlet_update(verlet_euler_step(cfg, b.clock().steps));
  const StepOutcome o = b.outcome();
  if (o.result.failure) return o.result;
  b.accept_verlet();
  return after_accepted_step(b, o.result);
}

// Symplectic: the predictor moves the state to n + ½ in place, so a new state the guard refuses
// is undone back to n (a refused Δt skips the update and leaves it there already).
template <class B>
StepResult symplectic_step(B& b, double dt_cap) {
  b.evaluate_step_start(false);  // the predictor rewrites *_old
  b.choose_step(dt_cap);
  if (std::optional<StepResult> known = b.known_failure()) return *known;
  b.symplectic_predict();
  b.evaluate_mid_step();
  b.symplectic_correct();
  const StepOutcome o = b.outcome();
  if (o.result.failure) {
    if (o.state_refused) b.restore_start_of_step();
    return o.result;
  }
  b.accept_symplectic();
  return after_accepted_step(b, o.result);
}

template <class B>
StepResult take_step(B& b, const SimulationConfig& cfg, double dt_cap) {
  return cfg.integrator == IntegratorType::kVerlet ? verlet_step(b, cfg, dt_cap) : symplectic_step(b, dt_cap);
}

}  // namespace sph
