# Rayleigh-Taylor instability, linear stage: 1800 kg/m³ over 1000 kg/m³ (Atwood 0.29) in a
# channel 0.1 m wide (periodic in x, one wavelength) and 0.2 m tall, interface y = 0.1 m +
# 2 mm·cos(2πx/0.1 m) (k a0 = 0.13), ν = 1e-4 m²/s in both. The mode grows from rest as
# a0 cosh(n t); linear theory with viscosity gives n = 12.9 1/s.
case_format: 2
name: rayleigh_taylor_2d
dimensions: 2
particle_spacing: 1.25e-3       # λ / 80
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: heavy
    density: 1800
    sound_speed_factor: 10      # c0 = 10·sqrt(g·0.2 m) = 14 m/s
    viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
  - name: light
    density: 1000
    sound_speed_factor: 10
    viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
gravity: { y: -9.81 }
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.1, y: 0.2 } }
    wave: { level: 0.1, amplitude: 0.002, wavelength: 0.1 }
    above_wave: true
    phase: 0
  - box: { min: { x: 0, y: 0 }, max: { x: 0.1, y: 0.2 } }
    wave: { level: 0.1, amplitude: 0.002, wavelength: 0.1 }
    phase: 1
containers:
  - inner: { min: { x: 0, y: 0 }, max: { x: 0.1, y: 0.2 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.02 }, max: { x: 0.1, y: 0.22 } }
  periodic_x: true
time: { end_time: 0.14, output_interval: 0.02, integrator: symplectic }
reference: { rayleigh_taylor: { sample_times: [0.08, 0.11, 0.14] } }
