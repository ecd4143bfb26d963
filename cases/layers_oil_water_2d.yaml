# Two layers at rest in a 2D tank: 0.2 m of oil (840 kg/m³) over 0.2 m of water (998 kg/m³).
# After settling, the pressure against the weight of the layers above, and the spurious velocities.
case_format: 2
name: layers_oil_water_2d
dimensions: 2
particle_spacing: 0.01
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed_factor: 10      # c0 = 10·sqrt(g·0.4 m) = 19.8 m/s
    viscosity: { artificial: { alpha: 0.1 } }
  - name: oil
    density: 840
    sound_speed_factor: 10
    viscosity: { artificial: { alpha: 0.1 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.4, y: 0.2 } }
    phase: 0
  - box: { min: { x: 0, y: 0.2 }, max: { x: 0.4, y: 0.4 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.4, y: 0.6 } }
    walls: [x_min, x_max, y_min]
time: { end_time: 1.5, output_interval: 0.25, integrator: symplectic }
reference: { hydrostatic: { sample_times: [0.5, 1.0, 1.5] } }
