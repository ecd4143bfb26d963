# The seed's four velocity pairs (oil, water in the 10 mm pipes) through the Y-junction
# (cases/y_junction_2d.yaml, which holds case 3), 4 s each, for the flow-pattern map:
#   sphctl sweep cases/sweeps/y_junction_regime_map.yaml --device cuda --watch
#   sphctl regime-map SWEEP -o runs/y_junction_map
# Each point sets its pair in the pipes and the legs, a quarter of it in the reservoirs and on
# their pistons (40 mm reservoirs feeding 10 mm pipes: the same flux), each reservoir's length
# (its piston's 4 s of travel and 5 cm more: the block's left end, the piston and the
# reservoir's two walls move with it), and the sound speed: 10 m/s where the fastest pipe is
# under 1 m/s (10 x the fastest feed, and 10 sqrt(g H) for the 9 cm the oil falls from its pipe
# to the duct's floor), 15 m/s for case 3's 1 m/s water. Expected (Carvalho 2021): case 1
# stratified smooth, 2 stratified wavy, 3 bubbly (dispersed), 4 dual continuous. Case 3, the
# longest (c0 15 and the longest water reservoir), runs last.
case: y_junction_2d.yaml
label: seed Y-junction regimes
points:
  - fluid_blocks[1].velocity.x: 0.085    # case 1: oil in its pipe
    fluid_blocks[4].velocity.x: 0.16    # water in its pipe
    fluid_blocks[2].velocity.x: 0.085
    fluid_blocks[5].velocity.x: 0.16
    fluid_blocks[0].velocity.x: 0.02125
    walls[0].motion.velocity.x: 0.02125
    fluid_blocks[3].velocity.x: 0.04
    walls[9].motion.velocity.x: 0.04
    fluid_blocks[0].box.min.x: -0.335    # the oil reservoir 0.135 m long
    walls[0].box.min.x: -0.337
    walls[0].box.max.x: -0.335
    walls[1].box.min.x: -0.337
    walls[2].box.min.x: -0.337
    fluid_blocks[3].box.min.x: -0.41    # the water reservoir 0.21 m long
    walls[9].box.min.x: -0.412
    walls[9].box.max.x: -0.41
    walls[10].box.min.x: -0.412
    walls[11].box.min.x: -0.412
    phases[0].sound_speed: 10
    phases[1].sound_speed: 10
  - fluid_blocks[1].velocity.x: 0.25    # case 2: oil in its pipe
    fluid_blocks[4].velocity.x: 0.2    # water in its pipe
    fluid_blocks[2].velocity.x: 0.25
    fluid_blocks[5].velocity.x: 0.2
    fluid_blocks[0].velocity.x: 0.0625
    walls[0].motion.velocity.x: 0.0625
    fluid_blocks[3].velocity.x: 0.05
    walls[9].motion.velocity.x: 0.05
    fluid_blocks[0].box.min.x: -0.5    # the oil reservoir 0.3 m long
    walls[0].box.min.x: -0.502
    walls[0].box.max.x: -0.5
    walls[1].box.min.x: -0.502
    walls[2].box.min.x: -0.502
    fluid_blocks[3].box.min.x: -0.45    # the water reservoir 0.25 m long
    walls[9].box.min.x: -0.452
    walls[9].box.max.x: -0.45
    walls[10].box.min.x: -0.452
    walls[11].box.min.x: -0.452
    phases[0].sound_speed: 10
    phases[1].sound_speed: 10
  - fluid_blocks[1].velocity.x: 0.65    # case 4: oil in its pipe
    fluid_blocks[4].velocity.x: 0.16    # water in its pipe
    fluid_blocks[2].velocity.x: 0.65
    fluid_blocks[5].velocity.x: 0.16
    fluid_blocks[0].velocity.x: 0.1625
    walls[0].motion.velocity.x: 0.1625
    fluid_blocks[3].velocity.x: 0.04
    walls[9].motion.velocity.x: 0.04
    fluid_blocks[0].box.min.x: -0.9    # the oil reservoir 0.7 m long
    walls[0].box.min.x: -0.902
    walls[0].box.max.x: -0.9
    walls[1].box.min.x: -0.902
    walls[2].box.min.x: -0.902
    fluid_blocks[3].box.min.x: -0.41    # the water reservoir 0.21 m long
    walls[9].box.min.x: -0.412
    walls[9].box.max.x: -0.41
    walls[10].box.min.x: -0.412
    walls[11].box.min.x: -0.412
    phases[0].sound_speed: 10
    phases[1].sound_speed: 10
  - fluid_blocks[1].velocity.x: 0.085    # case 3: oil in its pipe
    fluid_blocks[4].velocity.x: 1    # water in its pipe
    fluid_blocks[2].velocity.x: 0.085
    fluid_blocks[5].velocity.x: 1
    fluid_blocks[0].velocity.x: 0.02125
    walls[0].motion.velocity.x: 0.02125
    fluid_blocks[3].velocity.x: 0.25
    walls[9].motion.velocity.x: 0.25
    fluid_blocks[0].box.min.x: -0.335    # the oil reservoir 0.135 m long
    walls[0].box.min.x: -0.337
    walls[0].box.max.x: -0.335
    walls[1].box.min.x: -0.337
    walls[2].box.min.x: -0.337
    fluid_blocks[3].box.min.x: -1.25    # the water reservoir 1.05 m long
    walls[9].box.min.x: -1.252
    walls[9].box.max.x: -1.25
    walls[10].box.min.x: -1.252
    walls[11].box.min.x: -1.252
    phases[0].sound_speed: 15
    phases[1].sound_speed: 15
