# Open boundaries in 3D with every knob: the buffer depth (`layers`), the parked spares
# (`spares`) and inlet bands that cover part of the width (`y_min`, `y_max`): two jets side by
# side entering a square duct, the rest of the section fed at a lower velocity.
case_format: 2
name: inlet_buffers_3d
dimensions: 3
particle_spacing: 1.0e-3
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 3
  viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
fluid_blocks:
  - box: { min: { x: 0, y: 0, z: 0 }, max: { x: 0.03, y: 0.01, z: 0.01 } }
    velocity: { x: 0.05 }
containers:
  - inner: { min: { x: -0.005, y: 0, z: 0 }, max: { x: 0.035, y: 0.01, z: 0.01 } }
    walls: [y_min, y_max, z_min, z_max]
domain:
  box: { min: { x: -0.006, y: -0.004, z: -0.004 }, max: { x: 0.036, y: 0.014, z: 0.014 } }
open_boundaries:
  inlet_x: 0
  outlet_x: 0.03
  layers: 4
  spares: 0.5
  inlet:
    - { min: 0, max: 0.01, y_min: 0, y_max: 0.005, phase: 0, velocity: 0.1 }
    - { min: 0, max: 0.01, y_min: 0.005, y_max: 0.01, phase: 0, velocity: 0.05 }
time: { end_time: 0.2, output_interval: 0.05, integrator: symplectic }
