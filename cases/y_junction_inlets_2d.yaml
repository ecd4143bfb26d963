# The seed's Y-junction (cases/y_junction_2d.yaml: the same duct, legs, bends, pipes, splitter and
# walls) fed through inlets at the two pipes' ends instead of piston reservoirs: each phase enters
# its 10 mm pipe at x = -0.2 m at its pair velocity, the flux the reservoirs gave (docs/ducts.md).
# The reservoirs, their pistons and plates are gone, and with them the fluid that waited in them:
# the scene starts with the pipes and legs full and the duct empty, and its particles enter
# from the parked pool as the flow needs them. The pool must hold the whole run's inflow
# (nothing reaches the outlet of the 3 m duct in 4 s at these pairs), about U · D · t_feed / dp²
# a phase: `spares` says that as a multiple of each phase's particles between the planes
# (0.238 m of pipe and leg).
#   sphctl sweep cases/sweeps/y_junction_inlets_regime_map.yaml --watch
case_format: 2
name: y_junction_inlets_2d
dimensions: 2
particle_spacing: 5.0e-4
parameters:
  U_oil: { value: 0.085, unit: m/s, description: "the oil's velocity in its 10 mm pipe" }
  U_water: { value: 1.0, unit: m/s, description: "the water's velocity in its 10 mm pipe" }
  t_feed: { value: 4.0, unit: s, description: "how long the inlets feed (the run's span)" }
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
  # Oil: the 10 mm pipe (y from 72.2 to 82.2 mm) from the inlet plane at the pair's oil velocity,
  # then the 45° leg turned -45° about the duct's upper corner (0, 0.01), flowing down and right,
  # each at its own velocity along its own leg (the same flux throughout).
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
  # Water, the mirror image below the duct: the 10 mm pipe, then the leg turned +45° about the
  # lower corner (0, -0.01), flowing up and right.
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
  # The oil pipe's walls (2 mm, four layers), from 5 mm upstream of the inlet plane (its buffer
  # is 2 mm deep), cut at the bend.
  - name: oil_pipe_top
    box: { min: { x: -0.205, y: 0.082175 }, max: { x: -0.068, y: 0.084175 } }
    cuts: [ { point: { x: -0.074246, y: 0.077175 }, normal: { x: -0.92388, y: 0.382683 } } ]
  - name: oil_pipe_bottom
    box: { min: { x: -0.205, y: 0.070175 }, max: { x: -0.068, y: 0.072175 } }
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
  # The water pipe's walls.
  - name: water_pipe_bottom
    box: { min: { x: -0.205, y: -0.084175 }, max: { x: -0.068, y: -0.082175 } }
    cuts: [ { point: { x: -0.074246, y: -0.077175 }, normal: { x: -0.92388, y: -0.382683 } } ]
  - name: water_pipe_top
    box: { min: { x: -0.205, y: -0.072175 }, max: { x: -0.068, y: -0.070175 } }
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
# The inlet plane at the pipes' start, a band of each phase's pipe; the outlet at x = 3 m as in
# the piston case (fluid leaving is parked, and refills the inlets).
open_boundaries:
  inlet_x: -0.2
  outlet_x: 3.0
  # The pool holds the run's inflow (1.2 times: the holdup's changes) over the particles each
  # phase has between the planes at the start (its 0.238 m of pipe and leg, 10 mm wide).
  spares: "1.2 * max(U_oil, U_water) * t_feed / 0.238"
  inlet:
    - { name: water, min: -0.082175, max: -0.072175, phase: 0, velocity: U_water }
    - { name: oil, min: 0.072175, max: 0.082175, phase: 1, velocity: U_oil }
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
