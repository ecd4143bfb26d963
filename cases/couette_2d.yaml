# Start-up Couette flow: fluid 1 mm deep between a fixed plate below and a plate above that
# slides at 1e-3 m/s from t = 0; periodic in x; ν = 1e-6 m²/s. Against the series solution.
case_format: 2
name: couette_2d
dimensions: 2
particle_spacing: 5.0e-5
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 0.05             # m/s: 50 × the plate velocity
  viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 1.2e-3, y: 1.0e-3 } }
    walls: [y_min]
walls:
  - box: { min: { x: 0, y: 1.0e-3 }, max: { x: 1.2e-3, y: 1.4e-3 } }   # the sliding plate
    motion: { velocity: { x: 1.0e-3 } }
domain:
  box: { min: { x: 0, y: -0.5e-3 }, max: { x: 1.2e-3, y: 1.5e-3 } }
  periodic_x: true
time: { end_time: 1.0, output_interval: 0.1, integrator: symplectic }
reference: { couette: { sample_times: [0.05, 0.2, 1.0] } }
