# Mokos' cohesion of the lighter phase (`multiphase.cohesion_length`, Mokos et al. 2015;
# Douillet-Grellier et al. 2018 take the duct's height) and walls that take the oil's EOS
# (`boundary_phase: 1`): an oil layer resting on water, the oil's particles held together.
case_format: 2
name: oil_cohesion_2d
dimensions: 2
particle_spacing: 0.005
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed_factor: 10
    viscosity: { artificial: { alpha: 0.1 } }
  - name: oil
    density: 840
    sound_speed_factor: 10
    viscosity: { artificial: { alpha: 0.1 } }
multiphase: { cohesion_length: 0.1, boundary_phase: 1 }
density_diffusion: { kind: fourtakas, delta: 0.1 }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.2, y: 0.05 } }
    phase: 0
  - box: { min: { x: 0, y: 0.05 }, max: { x: 0.2, y: 0.1 } }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.2, y: 0.2 } }
    walls: [x_min, x_max, y_min]
time: { end_time: 0.5, output_interval: 0.05, integrator: symplectic }
