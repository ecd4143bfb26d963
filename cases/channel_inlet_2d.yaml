# A 2D channel fed through an inlet and drained through an outlet (open_boundaries; docs/ducts.md):
# plates H = 10 mm apart, 40 mm long, water-like fluid with ν = 1e-4 m²/s entering with the
# laminar profile of mean U = 0.1 m/s (Re = U H / ν = 10), which the duct must carry unchanged to
# the outlet: u = 6 U s (H - s) / H², compared over the second half, with the flux U H. The
# particles leaving the outlet come back through the inlet: the budget stays constant.
# For the entrance flow of a plug: --set open_boundaries.inlet[0].profile=INLET_PROFILE_UNIFORM.
case_format: 2
name: channel_inlet_2d
dimensions: 2
particle_spacing: 5.0e-4
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 3                # m/s: 20 × the peak velocity (0.15 m/s)
  viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.04, y: 0.01 } }
    velocity: { x: 0.1 }
containers:                     # the plates run past both buffers (2 mm deep here)
  - inner: { min: { x: -0.004, y: 0 }, max: { x: 0.044, y: 0.01 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: -0.005, y: -0.003 }, max: { x: 0.045, y: 0.013 } }
open_boundaries:
  inlet_x: 0
  outlet_x: 0.04
  inlet:
    - { min: 0, max: 0.01, phase: 0, velocity: 0.1, profile: laminar }
time: { end_time: 0.6, output_interval: 0.05, integrator: symplectic }
reference: { developed_channel: { sample_times: [0.3, 0.6], x_min: 0.02, x_max: 0.036 } }
