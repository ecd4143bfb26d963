# The seed's four velocity pairs (docs/ducts.md) over the periodic duct, one job each, for a
# flow-pattern map (sphctl sweep cases/sweeps/duct_regime_map.yaml --watch; sphctl regime-map SWEEP).
# Expected: case 1 stratified smooth, 2 stratified wavy, 3 bubbly (dispersed), 4 dual continuous.
case: ../duct_periodic_2d.yaml
label: seed duct regimes
points:
  - fluid_blocks[1].velocity.x: 0.085    # case 1
    fluid_blocks[0].velocity.x: 0.16
  - fluid_blocks[1].velocity.x: 0.25    # case 2
    fluid_blocks[0].velocity.x: 0.20
  - fluid_blocks[1].velocity.x: 0.085    # case 3
    fluid_blocks[0].velocity.x: 1.00
  - fluid_blocks[1].velocity.x: 0.65    # case 4
    fluid_blocks[0].velocity.x: 0.16
