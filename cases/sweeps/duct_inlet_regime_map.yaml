# The seed's four velocity pairs (docs/ducts.md) over the duct fed through inlets, one job each, for
# a flow-pattern map (sphctl sweep cases/sweeps/duct_inlet_regime_map.yaml --watch; sphctl
# regime-map SWEEP). Each point sets its pair on the inlet bands (the map's axes: oil, water) and
# on the blocks' start velocity, and a sound speed of at least 10 × the fastest inlet. Cases 3
# and 4 take the most spares (1: room for the duct to fill with either phase): with the default
# 0.3, case 3 ran out of water at 0.39 s (particle_budget) as its fast water layer thickened.
# Expected: case 1 stratified smooth, 2 stratified wavy, 3 bubbly (dispersed), 4 dual continuous.
# At the case's dp (1.25e-4 m, 270,000 slots) each point is a GPU job: case 1 ran its 4 s in
# 203 s on an H100; case 3, at c0 = 12 m/s, takes about 3 times the steps.
case: ../duct_inlet_2d.yaml
label: seed duct regimes, fed through inlets
points:
  - open_boundaries.inlet[1].velocity: 0.085    # case 1
    open_boundaries.inlet[0].velocity: 0.16
    fluid_blocks[1].velocity.x: 0.085
    fluid_blocks[0].velocity.x: 0.16
  - open_boundaries.inlet[1].velocity: 0.25    # case 2
    open_boundaries.inlet[0].velocity: 0.20
    fluid_blocks[1].velocity.x: 0.25
    fluid_blocks[0].velocity.x: 0.20
  - open_boundaries.inlet[1].velocity: 0.085    # case 3
    open_boundaries.inlet[0].velocity: 1.00
    fluid_blocks[1].velocity.x: 0.085
    fluid_blocks[0].velocity.x: 1.00
    phases[0].sound_speed: 12
    phases[1].sound_speed: 12
    open_boundaries.spares: 1
  - open_boundaries.inlet[1].velocity: 0.65    # case 4
    open_boundaries.inlet[0].velocity: 0.16
    fluid_blocks[1].velocity.x: 0.65
    fluid_blocks[0].velocity.x: 0.16
    phases[0].sound_speed: 7
    phases[1].sound_speed: 7
    open_boundaries.spares: 1
