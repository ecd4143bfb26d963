# A 2D drop that starts as an ellipse (a sphere's stretch) and oscillates in mode 2 under surface
# tension: semi-axes 1.1 R and R/1.1 (the circle's area), R = 2.5 mm, σ = 0.07 N/m, both liquids
# 1000 kg/m³ with ν = 1e-5 m²/s, in a 10 mm periodic box without gravity. Lamb's inviscid 2D
# frequency ω² = (n³ − n) σ / ((ρ_in + ρ_out) R³) gives a period of 54 ms for n = 2; viscosity
# damps it over a few periods. Watch it in ParaView (docs/paraview.md), coloured by phase.
case_format: 2
name: oscillating_drop_2d
dimensions: 2
particle_spacing: 1.25e-4       # R / 20
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: outer
    density: 1000
    sound_speed: 3
    viscosity: { laminar: { kinematic_viscosity: 1.0e-5 } }
  - name: drop
    density: 1000
    sound_speed: 3
    viscosity: { laminar: { kinematic_viscosity: 1.0e-5 } }
multiphase: { surface_tension: 0.07, background_pressure: 300 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
    sphere: { center: { x: 0.005, y: 0.005 }, radius: 0.0025, stretch: { x: 1.1, y: 0.9090909 } }
    outside_sphere: true
    phase: 0
  - box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
    sphere: { center: { x: 0.005, y: 0.005 }, radius: 0.0025, stretch: { x: 1.1, y: 0.9090909 } }
    phase: 1
domain:
  box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
  periodic_x: true
  periodic_y: true
time: { end_time: 0.16, output_interval: 0.004, integrator: symplectic }
