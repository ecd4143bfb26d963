# Still water in a 2D tank: after settling, pressure against ρ g (H - y).
case_format: 2
name: hydrostatic_2d
dimensions: 2
particle_spacing: 0.01
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed_factor: 10        # c0 = 10·sqrt(g·0.5 m) = 22 m/s
  viscosity: { artificial: { alpha: 0.1 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 1, y: 0.5 } }
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 1, y: 0.8 } }
    walls: [x_min, x_max, y_min]
time: { end_time: 1.5, output_interval: 0.25, integrator: symplectic }
reference: { hydrostatic: { sample_times: [0.5, 1.0, 1.5] } }
