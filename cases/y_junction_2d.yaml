# The seed's duct fed through a 45° Y-junction (§4.3; SPEC §2.3): a horizontal main duct 3 m
# long, D = 20 mm (its inlet at x = 0, y from -10 to 10 mm, closed at x = 3 m), fed by two pipes
# of 10 mm at 45°: oil from above-left into its upper half, water from below-left into its lower
# half. The pipes start full and are emptied by pistons at the seed's case-3 velocities (oil
# 0.085, water 1.0 m/s) for 4 s, so the water pipe holds the 4 m the piston travels (the seed's
# "reservoirs in the form of tubes"). The main duct starts empty.
# Geometry: each pipe is drawn as the half of the duct it feeds, extended to the left of x = 0,
# then turned by ±45° about the duct's corner on its side; a short splitter closes the wedge
# between the pipes' inner walls.
# dp = 5e-4 m: about 190,000 particles (the seed's resolution is not given; it had 197,367).
name: y_junction_2d
dimensions: 2
particle_spacing: 5.0e-4
smoothing: { kernel: KERNEL_WENDLAND_C2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    # m/s: the 1 m/s water jet strikes the duct's floor and compresses it by about v/c0 (15 m/s
    # gave 6.7 %, past the 5 % limit, at t = 0.093 s on the GPU); 25 m/s keeps it near 4 %.
    sound_speed: 25
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed: 25
    viscosity: { artificial: { alpha: 0.045 } }
density_diffusion: { kind: DENSITY_DIFFUSION_FOURTAKAS, delta: 0.1 }
shifting: { mode: SHIFTING_FULL }
gravity: { y: -9.81 }
fluid_blocks:
  # Oil pipe: turned -45° about the duct's upper corner (0, 0.01); flows down and right.
  - box: { min: { x: -0.5, y: 0 }, max: { x: 0, y: 0.01 } }
    phase: 1
    velocity: { x: 0.085 }      # the piston's, in the pipe's frame (turned with it): no water hammer at the start
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
  # Water pipe: turned +45° about the lower corner (0, -0.01); flows up and right.
  - box: { min: { x: -4.2, y: -0.01 }, max: { x: 0, y: 0 } }
    phase: 0
    velocity: { x: 1.0 }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
walls:
  # Oil pipe: outer wall, inner wall, piston (in the pipe's frame).
  - box: { min: { x: -0.502, y: 0.01 }, max: { x: 0, y: 0.012 } }
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
  - box: { min: { x: -0.502, y: -0.002 }, max: { x: 0, y: 0 } }
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
  - box: { min: { x: -0.502, y: 0 }, max: { x: -0.5, y: 0.01 } }
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
    motion: { velocity: { x: 0.085 } }
  # Water pipe: outer wall, inner wall, piston.
  - box: { min: { x: -4.202, y: -0.012 }, max: { x: 0, y: -0.01 } }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
  - box: { min: { x: -4.202, y: 0 }, max: { x: 0, y: 0.002 } }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
  - box: { min: { x: -4.202, y: -0.01 }, max: { x: -4.2, y: 0 } }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
    motion: { velocity: { x: 1.0 } }
  # The splitter between the pipes' inner walls.
  - box: { min: { x: -0.0105, y: -0.0014 }, max: { x: -0.0085, y: 0.0014 } }
  # Main duct: top and bottom walls, and the closed far end.
  - box: { min: { x: 0.0015, y: 0.01 }, max: { x: 3.0, y: 0.012 } }
  - box: { min: { x: 0.0015, y: -0.012 }, max: { x: 3.0, y: -0.01 } }
  - box: { min: { x: 3.0, y: -0.012 }, max: { x: 3.002, y: 0.012 } }
time: { end_time: 4.0, output_interval: 0.1, integrator: INTEGRATOR_SYMPLECTIC }
stability: { max_density_error: 0.05 }
flow_regime: { duct_bottom: -0.01, duct_top: 0.01, x_min: 0.05, x_max: 3.0 }
