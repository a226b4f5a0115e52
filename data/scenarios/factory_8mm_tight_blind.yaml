# Isaac Gym Factory 8 mm rectangular peg, tight fit (part A: 8.0 x 7.0 mm with bevelled vertical
# edges, z in [0, 0.05]) and its hole plate made blind by a floor (part B:
# ../models/constructed/factory_8mm_hole_with_floor.obj, the Factory plate's 25 x 25 mm, top
# z = 0.008992, hole 8.144 x 7.134 mm, on a 2 mm floor: the hole's floor at z = 0). Clearance
# 0.072 mm per side along x, 0.067 along y. Units are metres.
name: factory_8mm_tight_blind
description: >-
  Tight 8 mm peg standing on the plate beside the hole (bottom face flat on the top face); goal:
  seated on the hole's floor (identity pose: bottom face flat on the floor). Compliant: the peg
  slides to the rim, tilts over it, pivots in against the far wall and slides down.
units: m
moving: {mesh: ../models/third_party/isaacgymenvs-factory/factory_rectangular_peg_8mm_tight_subdiv_3x.obj}
fixed: {mesh: ../models/constructed/factory_8mm_hole_with_floor.obj}
compliant: true
start:
  pose: [0.0083, 0, 0.008992, 1, 0, 0, 0]   # peg x in [0.0043, 0.0123], all on the top face
goal:
  pose: [0, 0, 0, 1, 0, 0, 0]   # seated: the peg's bottom on the hole's floor z = 0
