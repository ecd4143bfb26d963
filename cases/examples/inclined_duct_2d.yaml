# An inclined duct: `inclination_deg` turns gravity so that the x axis rises 10° above the
# horizontal. Oil over water at rest in a periodic duct; the interface stays level in the world
# frame, so it tilts across the duct.
case_format: 2
name: inclined_duct_2d
dimensions: 2
particle_spacing: 0.002
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
inclination_deg: 10
phases:
  - name: water
    density: 998
    sound_speed: 10
    viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
  - name: oil
    density: 850
    sound_speed: 10
    viscosity: { laminar: { kinematic_viscosity: 5.0e-5 } }
multiphase: { background_pressure: 100 }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.2, y: 0.02 } }
    phase: 0
  - box: { min: { x: 0, y: 0.02 }, max: { x: 0.2, y: 0.04 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.2, y: 0.04 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.01 }, max: { x: 0.2, y: 0.05 } }
  periodic_x: true
time: { end_time: 0.5, output_interval: 0.05, integrator: symplectic }
