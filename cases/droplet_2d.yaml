# A 2D drop at rest (Laplace's law): a disc of radius 2.5 mm of one liquid in another, both
# 1000 kg/m³, σ = 0.07 N/m, in a 10 mm periodic box without gravity. After the capillary waves
# have settled (viscously, R²/ν = 0.06 s) the pressure inside exceeds the outside by σ/R = 28 Pa.
# The second radius of the validation: --set fluid_blocks[0].sphere.radius=0.0015 --set
# fluid_blocks[1].sphere.radius=0.0015.
case_format: 2
name: droplet_2d
dimensions: 2
particle_spacing: 1.25e-4       # R / 20
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: outer
    density: 1000
    sound_speed: 3              # ρc² = 9 kPa: σ/R changes ρ by 0.3%
    viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
  - name: drop
    density: 1000
    sound_speed: 3
    viscosity: { laminar: { kinematic_viscosity: 1.0e-4 } }
multiphase: { surface_tension: 0.07, background_pressure: 300 }   # P_f keeps the interface free of negative pressure
fluid_blocks:
  - box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
    sphere: { center: { x: 0.005, y: 0.005 }, radius: 0.0025 }
    outside_sphere: true
    phase: 0
  - box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
    sphere: { center: { x: 0.005, y: 0.005 }, radius: 0.0025 }
    phase: 1
domain:
  box: { min: { x: 0, y: 0 }, max: { x: 0.01, y: 0.01 } }
  periodic_x: true
  periodic_y: true
time: { end_time: 0.12, output_interval: 0.01, integrator: symplectic }
reference: { droplet: { sample_times: [0.08, 0.1, 0.12] } }
