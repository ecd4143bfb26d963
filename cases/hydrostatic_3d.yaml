# Still water in a 3D tank: after settling, pressure against ρ g (H - z).
case_format: 2
name: hydrostatic_3d
dimensions: 3
particle_spacing: 0.01
smoothing: { kernel: wendland_c2, coef_h: 1.0 }
fluid:
  density: 1000
  sound_speed_factor: 10
  viscosity: { artificial: { alpha: 0.1 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { z: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0, z: 0 }, max: { x: 0.3, y: 0.3, z: 0.3 } }
containers:
  - inner: { min: { x: 0, y: 0, z: 0 }, max: { x: 0.3, y: 0.3, z: 0.45 } }
    walls: [x_min, x_max, y_min, y_max, z_min]
time: { end_time: 1.0, output_interval: 0.25, integrator: symplectic }
reference: { hydrostatic: { sample_times: [0.5, 1.0] } }
