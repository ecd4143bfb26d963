# Two layers at rest in a closed 2D tank: 0.2 m of air (1.2 kg/m³) over 0.2 m of water
# (1000 kg/m³), density ratio 1:833. Air gets 10× water's sound speed (its stiffness B is then
# 1/8 of water's, enough to hold the water's pressure changes) and a background pressure keeps
# every pressure positive. No cohesion term: in a closed tank it only offsets the level (see
# docs/stability.md). After settling: pressure against the weight of the layers, and the
# spurious velocities.
case_format: 2
name: layers_air_water_2d
dimensions: 2
particle_spacing: 0.01
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 1000
    sound_speed: 20
    viscosity: { artificial: { alpha: 0.1 } }
  - name: air
    density: 1.2
    sound_speed: 200
    viscosity: { artificial: { alpha: 0.1 } }
multiphase: { background_pressure: 1000 }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.4, y: 0.2 } }
    phase: 0
  - box: { min: { x: 0, y: 0.2 }, max: { x: 0.4, y: 0.4 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.4, y: 0.4 } }
    walls: [x_min, x_max, y_min, y_max]
time: { end_time: 1.0, output_interval: 0.25, integrator: symplectic }
reference: { hydrostatic: { sample_times: [0.5, 1.0] } }
