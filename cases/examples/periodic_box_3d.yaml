# A 3D channel periodic in x and z (`periodic_z`), walls top and bottom, driven by a body force:
# the 3D counterpart of poiseuille_2d.yaml, at a coarse spacing.
case_format: 2
name: periodic_box_3d
dimensions: 3
particle_spacing: 1.0e-4
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
fluid:
  density: 1000
  sound_speed: 0.01
  viscosity: { laminar: { kinematic_viscosity: 1.0e-6 } }
gravity: { x: 2.0e-4 }
fluid_blocks:
  - box: { min: { x: 0, y: 0, z: 0 }, max: { x: 1.6e-3, y: 1.0e-3, z: 1.6e-3 } }
containers:
  - inner: { min: { x: 0, y: 0, z: 0 }, max: { x: 1.6e-3, y: 1.0e-3, z: 1.6e-3 } }
    walls: [y_min, y_max]
domain:
  box: { min: { x: 0, y: -0.5e-3, z: 0 }, max: { x: 1.6e-3, y: 1.5e-3, z: 1.6e-3 } }
  periodic_x: true
  periodic_z: true
time: { end_time: 0.1, output_interval: 0.02, integrator: symplectic }
