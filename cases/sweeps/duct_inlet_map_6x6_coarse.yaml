# A 6 x 6 flow-pattern map of the duct fed through inlets, coarse (dp 5e-4 m, 2 s, labelled every
# 0.25 s): 36 jobs over the pair, the sound speed worked out by the base case for each.
#   sphctl sweep cases/sweeps/duct_inlet_map_6x6_coarse.yaml --watch
#   sphctl regime-map SWEEP --reference cases/maps/kelvin_helmholtz_5mm_layers.json
case: ../duct_inlet_2d.yaml
label: fed duct, 6 x 6 map, coarse
set: { particle_spacing: 5.0e-4, time.end_time: 2.0, time.output_interval: 0.25, open_boundaries.spares: 1 }
grid:
  U_oil: [0.05, 0.1, 0.2, 0.35, 0.5, 0.7]
  U_water: [0.05, 0.1, 0.2, 0.35, 0.5, 1.0]
