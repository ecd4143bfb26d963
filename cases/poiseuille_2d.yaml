# Start-up plane Poiseuille flow (Morris, Fox & Zhu 1997): plates 1 mm apart, periodic in x over 1.2 mm,
# driven from rest by a body force F = 2e-4 m/s²; ν = 1e-6 m²/s, peak velocity 2.5e-5 m/s.
# Velocity profile against the series solution at four times.
case_format: 2
name: poiseuille_2d
dimensions: 2
particle_spacing: 5.0e-5
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 0.01             # m/s: 400 × the peak velocity
  viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
gravity: { x: 2.0e-4 }           # the driving body force, m/s²
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.5e-3 }, max: { x: 1.2e-3, y: 1.5e-3 } }
  periodic_x: true
time: { end_time: 0.5, output_interval: 0.05, integrator: symplectic }
reference: { poiseuille: { sample_times: [0.0225, 0.045, 0.1125, 0.5] } }
