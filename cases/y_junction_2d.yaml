# The seed's duct fed through a 45° Y-junction (Carvalho 2021, §4.3; docs/ducts.md): a horizontal main duct 3 m
# long, D = 20 mm (its inlet at x = 0, y from -10 to 10 mm, an outlet at x = 3 m), fed by two pipes
# of 10 mm: oil from above-left into its upper half, water from below-left into its lower half.
# As in the seed ("two horizontal tubes that serve as reservoirs"), each pipe is fed from a
# horizontal reservoir emptied by a piston for 4 s, that turns through a mitred bend into a 0.1 m
# leg at 45° meeting the duct. Both reservoirs are 40 mm wide, their pistons at a quarter of the
# pipe's velocity, and end in a plate with the 10 mm pipe's opening (a sudden contraction) 0.13 m
# before the bend; each is as long as its piston's 4 s of travel and 5 cm more. This file holds
# the seed's case 3 (oil 0.085, water 1.0 m/s in the pipes). The pair is two parameters, U_oil and
# U_water: the reservoirs' lengths, the pistons' speeds and the sound speed follow from them by the
# expressions below, so a sweep sets the pair alone (cases/sweeps/y_junction_regime_map.yaml).
# The main duct starts empty.
# Geometry: each 45° leg is drawn as the half of the duct it feeds, extended to the left of
# x = 0 and turned by ±45° about the duct's corner on its side; its centreline meets the
# reservoir's at the bend's corner C = (-0.074246, ∓0.077175), where both legs are cut by the
# plane bisecting the turn (normal at ±22.5°); a short splitter closes the wedge between the
# legs' inner walls.
# Why horizontal reservoirs: a reservoir pipe rising at 45° over the piston's 4 m would stand
# 2.9 m of water on the piston, 29 kPa, a compression of 4.7 % at c0 = 25 m/s; the column,
# starting at ρ0, falls onto the piston and the run stopped by its density limit at 0.155 s
# (c0 25) or 0.093 s (c0 15). Laid flat the head is 7 cm (0.1 %).
# Why wide reservoirs: a 10 mm water reservoir would be 4 m long, and pushing 4 m of water at
# 1 m/s through its walls' friction takes 12 mu U L / D^2 = 7.7 kPa (mu from the artificial
# viscosity), 3.4 % of compression at the piston's face: the GPU run stopped at 0.45 s, a particle
# squeezed past 10 % at the piston's corner. 40 mm at 0.25 m/s over 1 m has 1/256 of that loss;
# the contraction costs about half a dynamic head, 250 Pa (0.1 %).
# dp = 5e-4 m: 280,000 particles for case 3 (the seed's resolution is not given; it had 197,367
# in all).
case_format: 2
name: y_junction_2d
dimensions: 2
particle_spacing: 5.0e-4
parameters:
  U_oil: { value: 0.085, unit: m/s, description: "the oil's velocity in its 10 mm pipe" }
  U_water: { value: 1.0, unit: m/s, description: "the water's velocity in its 10 mm pipe" }
  t_feed: { value: 4.0, unit: s, description: "how long the pistons push (the run's span)" }
  # Each reservoir is as long as its piston's travel (a quarter of the pipe's velocity: 40 mm
  # reservoirs feed 10 mm pipes) and 5 cm more; it ends at the plate at x = -0.2 m. These are the
  # x of each piston's face.
  oil_piston_x: { value: "-(0.25 + U_oil / 4 * t_feed)", unit: m }
  water_piston_x: { value: "-(0.25 + U_water / 4 * t_feed)", unit: m }
  # 10 times the fastest feed, and 10 sqrt(g H) for the 9 cm the oil falls from its pipe to the
  # duct's floor: 10 m/s below 2/3 m/s in a pipe, 15 times the pipe's velocity above (15 m/s for
  # case 3's 1 m/s water: the flow's own compression, about (v/c0)², stays under 1 % and the
  # time step as long as that allows).
  c0: { value: "max(10, 15 * max(U_oil, U_water))", unit: m/s }
smoothing: { kernel: wendland_c2, coef_h: 1.2 }
phases:
  - name: water
    density: 998
    sound_speed: c0
    viscosity: { artificial: { alpha: 0.01 } }
  - name: oil
    density: 840
    sound_speed: c0
    viscosity: { artificial: { alpha: 0.045 } }
density_diffusion: { kind: fourtakas, delta: 0.1 }
shifting: { mode: full }
gravity: { y: -9.81 }
fluid_blocks:
  # Oil: the 40 mm reservoir (y from 57.2 to 97.2 mm) at a quarter of the pipe's velocity, the
  # 10 mm pipe from the contraction (y from 72.2 to 82.2 mm) at the pair's oil velocity, then the
  # 45° leg turned -45° about the duct's upper corner (0, 0.01), flowing down and right. Each
  # starts at its own velocity along its own leg (the same flux throughout: no water hammer at
  # the start).
  - name: oil_reservoir
    box: { min: { x: oil_piston_x, y: 0.057175 }, max: { x: -0.2, y: 0.097175 } }
    phase: 1
    velocity: { x: U_oil / 4 }
  - name: oil_pipe
    box: { min: { x: -0.2, y: 0.072175 }, max: { x: -0.068, y: 0.082175 } }
    phase: 1
    velocity: { x: U_oil }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: -0.92388, y: 0.382683 } } ]
  - name: oil_leg
    box: { min: { x: -0.106, y: 0 }, max: { x: 0, y: 0.01 } }
    phase: 1
    velocity: { x: U_oil }      # in the leg's frame (turned with it)
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: 0.92388, y: -0.382683 } } ]
  # Water, the mirror image below the duct: the 40 mm reservoir (y from -97.2 to -57.2 mm), the
  # 10 mm pipe, then the leg turned +45° about the lower corner (0, -0.01), flowing up and right.
  - name: water_reservoir
    box: { min: { x: water_piston_x, y: -0.097175 }, max: { x: -0.2, y: -0.057175 } }
    phase: 0
    velocity: { x: U_water / 4 }
  - name: water_pipe
    box: { min: { x: -0.2, y: -0.082175 }, max: { x: -0.068, y: -0.072175 } }
    phase: 0
    velocity: { x: U_water }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: -0.92388, y: -0.382683 } } ]
  - name: water_leg
    box: { min: { x: -0.106, y: -0.01 }, max: { x: 0, y: 0 } }
    phase: 0
    velocity: { x: U_water }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: 0.92388, y: 0.382683 } } ]
walls:
  # The oil's piston, its reservoir's walls (2 mm, four layers), the end plate above and below
  # the pipe's opening, the pipe's walls (cut at the bend).
  - name: oil_piston
    box: { min: { x: oil_piston_x - 0.002, y: 0.057175 }, max: { x: oil_piston_x, y: 0.097175 } }
    motion: { velocity: { x: U_oil / 4 } }
  - name: oil_reservoir_top
    box: { min: { x: oil_piston_x - 0.002, y: 0.097175 }, max: { x: -0.2, y: 0.099175 } }
  - name: oil_reservoir_bottom
    box: { min: { x: oil_piston_x - 0.002, y: 0.055175 }, max: { x: -0.2, y: 0.057175 } }
  - name: oil_plate_top
    box: { min: { x: -0.2, y: 0.082175 }, max: { x: -0.198, y: 0.099175 } }
  - name: oil_plate_bottom
    box: { min: { x: -0.2, y: 0.055175 }, max: { x: -0.198, y: 0.072175 } }
  - name: oil_pipe_top
    box: { min: { x: -0.198, y: 0.082175 }, max: { x: -0.068, y: 0.084175 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: -0.92388, y: 0.382683 } } ]
  - name: oil_pipe_bottom
    box: { min: { x: -0.198, y: 0.070175 }, max: { x: -0.068, y: 0.072175 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: -0.92388, y: 0.382683 } } ]
  # The oil leg's outer and inner walls (in the leg's frame).
  - name: oil_leg_outer
    box: { min: { x: -0.106, y: 0.01 }, max: { x: 0, y: 0.012 } }
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: 0.92388, y: -0.382683 } } ]
  - name: oil_leg_inner
    box: { min: { x: -0.106, y: -0.002 }, max: { x: 0, y: 0 } }
    rotation: { angle_deg: -45, pivot: { x: 0, y: 0.01 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: 0.92388, y: -0.382683 } } ]
  # The water's piston, its reservoir's walls, the end plate below and above the pipe's opening,
  # the pipe's walls.
  - name: water_piston
    box: { min: { x: water_piston_x - 0.002, y: -0.097175 }, max: { x: water_piston_x, y: -0.057175 } }
    motion: { velocity: { x: U_water / 4 } }
  - name: water_reservoir_bottom
    box: { min: { x: water_piston_x - 0.002, y: -0.099175 }, max: { x: -0.2, y: -0.097175 } }
  - name: water_reservoir_top
    box: { min: { x: water_piston_x - 0.002, y: -0.057175 }, max: { x: -0.2, y: -0.055175 } }
  - name: water_plate_bottom
    box: { min: { x: -0.2, y: -0.099175 }, max: { x: -0.198, y: -0.082175 } }
  - name: water_plate_top
    box: { min: { x: -0.2, y: -0.072175 }, max: { x: -0.198, y: -0.055175 } }
  - name: water_pipe_bottom
    box: { min: { x: -0.198, y: -0.084175 }, max: { x: -0.068, y: -0.082175 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: -0.92388, y: -0.382683 } } ]
  - name: water_pipe_top
    box: { min: { x: -0.198, y: -0.072175 }, max: { x: -0.068, y: -0.070175 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: -0.92388, y: -0.382683 } } ]
  # The water leg's outer and inner walls.
  - name: water_leg_outer
    box: { min: { x: -0.106, y: -0.012 }, max: { x: 0, y: -0.01 } }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: 0.92388, y: 0.382683 } } ]
  - name: water_leg_inner
    box: { min: { x: -0.106, y: 0 }, max: { x: 0, y: 0.002 } }
    rotation: { angle_deg: 45, pivot: { x: 0, y: -0.01 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: 0.92388, y: 0.382683 } } ]
  # The splitter between the legs' inner walls, as tall as the gap between their tips (3.8 mm):
  # 2.8 mm left a hole of 3 dp through which fluid left the duct for the space between the legs.
  - name: splitter
    box: { min: { x: -0.0105, y: -0.0019 }, max: { x: -0.0085, y: 0.0019 } }
  # The main duct's top and bottom walls, 1 cm past the outlet plane (its buffer is 1.5 mm deep).
  - name: duct_top
    box: { min: { x: 0.0015, y: 0.01 }, max: { x: 3.01, y: 0.012 } }
  - name: duct_bottom
    box: { min: { x: 0.0015, y: -0.012 }, max: { x: 3.01, y: -0.01 } }
  # The wedges between each leg's outer wall and the duct's wall, where the 45° turn leaves the
  # two walls' ends 1.5 mm apart at the fluid's side: each is trimmed to the duct's side of the
  # leg's end face. With them, no gap in the walls between the fluid and the outside is wider
  # than 1.2 dp (tests/unit/case_file_test.cpp).
  - name: junction_top
    box: { min: { x: 0, y: 0.01 }, max: { x: 0.0015, y: 0.012 } }
    cuts: [ { point: { x: 0, y: 0.01 }, normal: { x: 0.707107, y: -0.707107 } } ]
  - name: junction_bottom
    box: { min: { x: 0, y: -0.012 }, max: { x: 0.0015, y: -0.01 } }
    cuts: [ { point: { x: 0, y: -0.01 }, normal: { x: 0.707107, y: 0.707107 } } ]
# An outlet alone at x = 3 m (no inlet bands: the pistons feed the duct). With the far end closed,
# the GPU run stopped at 2.06 s: the water front reached it at 2.3 m/s and struck it, a water
# hammer of v/c0 = 15 %. The seed's duct is 3 m long with nothing said of its end; DualSPHysics
# drops particles that leave the domain, which an open end is. Fluid leaving is parked (frames
# leave it out); inlet_x, upstream of all the fluid (the water piston is at -1.25 m), only parks
# fluid that might drift back past it (5 cm upstream of the farther piston, at least 1.3 m).
open_boundaries: { inlet_x: "min(-1.3, min(oil_piston_x, water_piston_x) - 0.05)", outlet_x: 3.0 }
# Verlet: one force evaluation a step against Symplectic's two, at the same step (docs/ducts.md:
# through the jets' first splash both keep the density error at 1.6 %).
time: { end_time: t_feed, output_interval: 0.1, integrator: verlet }
# 15 %: the splashes of the water jet in the empty duct strike its floor at 1.4 to 3 m/s, a
# transient compression of up to v/c0 = 20 % at one or two particles. At 5 % the run stopped at
# 0.10 s; at 10 % it passed on the GPU's IEEE build (9.6 % at most) but stopped at 0.103 s with
# its fast-math build and with the neighbour lists (a particle at (2.6, 1.6) m/s, 10.1 %): the
# sums' order and rounding decide which splash reaches the limit first.
stability: { max_density_error: 0.15 }
flow_regime: { duct_bottom: -0.01, duct_top: 0.01, x_min: 0.05, x_max: 3.0 }
