# Carvalho's (2021) two-phase Couette flow (§4.1, Table 1): plates 1 mm apart, the lower one at rest,
# the upper one sliding at 1e-3 m/s in x; each phase 0.5 mm thick; periodic in x; no gravity.
# Against the steady piecewise-linear profile (docs/validation.md), with Carvalho's (2021) %RMSE measure.
case_format: 2
name: couette_two_phase_2d
dimensions: 2
particle_spacing: 5.0e-5
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: lower
    density: 1000
    sound_speed: 0.05           # m/s: 50 × the plate velocity
    viscosity: { laminar: { kinematic_viscosity: 0.5e-6 } }
  - name: upper
    density: 2000
    sound_speed: 0.05
    viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 0.5e-3 } }
    phase: 0
  - box: { min: { x: 0, y: 0.5e-3 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    walls: [y_min]
walls:
  - box: { min: { x: 0, y: 1.0e-3 }, max: { x: 1.2e-3, y: 1.4e-3 } }   # the sliding plate
    motion: { velocity: { x: 1.0e-3 } }
domain:
  box: { min: { x: 0, y: -0.5e-3 }, max: { x: 1.2e-3, y: 1.5e-3 } }
  periodic_x: true
time: { end_time: 3.0, output_interval: 0.5, integrator: symplectic }
reference: { couette: { sample_times: [1.0, 2.0, 3.0] } }
