# The seed's four velocity pairs over the duct fed through inlets at the case's own spacing
# (dp 1.25e-4 m, 40 particles per layer), for 2 s, labelled every 0.25 s: the span and the frames
# of duct_inlet_regime_map_coarse.yaml, so the two read side by side (docs/ducts.md). A GPU
# sweep (about 11 minutes on an H100, case 3 nearly half of it):
#   sphctl sweep cases/sweeps/duct_inlet_regime_map_2s.yaml --device cuda --watch
#   sphctl regime-map SWEEP --x open_boundaries.inlet[1].velocity --y open_boundaries.inlet[0].velocity
case: duct_inlet_2d.yaml
label: seed duct regimes, fed through inlets, 2 s
points:
  - open_boundaries.inlet[1].velocity: 0.085    # case 1
    time.end_time: 2.0
    time.output_interval: 0.25
    open_boundaries.inlet[0].velocity: 0.16
    fluid_blocks[1].velocity.x: 0.085
    fluid_blocks[0].velocity.x: 0.16
  - open_boundaries.inlet[1].velocity: 0.25    # case 2
    time.end_time: 2.0
    time.output_interval: 0.25
    open_boundaries.inlet[0].velocity: 0.20
    fluid_blocks[1].velocity.x: 0.25
    fluid_blocks[0].velocity.x: 0.20
  - open_boundaries.inlet[1].velocity: 0.085    # case 3
    time.end_time: 2.0
    time.output_interval: 0.25
    open_boundaries.inlet[0].velocity: 1.00
    fluid_blocks[1].velocity.x: 0.085
    fluid_blocks[0].velocity.x: 1.00
    phases[0].sound_speed: 12
    phases[1].sound_speed: 12
    open_boundaries.spares: 1
  - open_boundaries.inlet[1].velocity: 0.65    # case 4
    time.end_time: 2.0
    time.output_interval: 0.25
    open_boundaries.inlet[0].velocity: 0.16
    fluid_blocks[1].velocity.x: 0.65
    fluid_blocks[0].velocity.x: 0.16
    phases[0].sound_speed: 7
    phases[1].sound_speed: 7
    open_boundaries.spares: 1
