# Two-phase plane Poiseuille flow at a viscosity ratio of 10: plates 1 mm apart, periodic in x
# over 1.2 mm, driven by a body force of 1e-3 m/s² along x; a layer of ν = 1e-6 m²/s under a
# layer of ν = 1e-5 m²/s, 0.5 mm each, both 1000 kg/m³. Against the steady piecewise-parabolic
# profile (peak 4.4e-5 m/s in the lower layer).
case_format: 2
name: poiseuille_two_phase_2d
dimensions: 2
particle_spacing: 5.0e-5
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: thin
    density: 1000
    sound_speed: 0.01           # m/s: 230 × the peak velocity
    viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
  - name: thick
    density: 1000
    sound_speed: 0.01
    viscosity: { laminar: { kinematic_viscosity: 1.0e-5 } }
gravity: { x: 1.0e-3 }           # the driving body force, m/s²
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 0.5e-3 } }
    phase: 0
  - box: { min: { x: 0, y: 0.5e-3 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.5e-3 }, max: { x: 1.2e-3, y: 1.5e-3 } }
  periodic_x: true
time: { end_time: 1.0, output_interval: 0.1, integrator: symplectic }
reference: { poiseuille: { sample_times: [0.6, 0.8, 1.0] } }
