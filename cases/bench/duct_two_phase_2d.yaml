# The two-phase throughput benchmark (docs/performance.md, bench/sets.txt): oil over water in a
# periodic 2D duct, D = 10 mm, 0.1 m long, dp 1e-4 m (100 particles across: 100,000 fluid
# particles), the seed's case-2 velocities (oil 0.25, water 0.20 m/s), artificial viscosity,
# Fourtakas δ-SPH, with surface tension (σ = 0.03 N/m, the oil–water pair) and full shifting: the
# two terms that cost most. The sets turn them off (multiphase.surface_tension=0,
# shifting.mode=SHIFTING_MODE_NONE) to show what they cost, and lengthen the duct
# (*.max.x) for a larger run.
case_format: 2
name: duct_two_phase_2d
dimensions: 2
particle_spacing: 1.0e-4
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed_factor: 10      # c0 = 10 sqrt(g H), H the tallest block's height
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed_factor: 10
    viscosity: { artificial: { alpha: 0.045 } }
multiphase: { surface_tension: 0.03 }
density_diffusion: { kind: fourtakas, delta: 0.1 }
shifting: { mode: full }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.1, y: 0.005 } }
    phase: 0
    velocity: { x: 0.20 }
  - box: { min: { x: 0, y: 0.005 }, max: { x: 0.1, y: 0.010 } }
    phase: 1
    velocity: { x: 0.25 }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.1, y: 0.010 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.005 }, max: { x: 0.1, y: 0.015 } }
  periodic_x: true
time: { end_time: 0.02, output_interval: 0, integrator: symplectic, cfl: 0.2 }
stability: { max_density_error: 0.1 }
