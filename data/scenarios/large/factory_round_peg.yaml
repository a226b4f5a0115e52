# Isaac Gym Factory 8 mm round peg, loose fit (part A: 434 faces, radius 0.003993 as printed,
# z in [0, 0.05]) and its hole plate (part B: 25 x 25 x 8.992 mm plate, z in [0, 0.008992], round
# through-hole of radius 0.00405). Units are metres. Kept out of data/scenarios/ itself, whose
# every scenario the test suite graphs and views: this pair is the scale case of the issue
# "scale with the mesh" (its closing note gives the sampling and graph times).
name: factory_round_peg
description: >-
  Round peg standing on the plate's top face beside the hole (one f-f contact); goal: the peg in
  the hole, its bottom flush with the plate bottom (the identity pose; no contact, the fit is
  loose).
units: m
moving: {mesh: ../../models/third_party/isaacgymenvs-factory/factory_round_peg_8mm_loose.obj}
fixed: {mesh: ../../models/third_party/isaacgymenvs-factory/factory_round_hole_8mm_subdiv_3x.obj}
# Peg bottom z = 0 on the top face z = 0.008992; centred at x = 0.0083 its footprint spans
# x in [0.0083 - 0.003993, 0.0083 + 0.003993] = [0.004307, 0.012293]: clear of the hole's rim
# (0.00405) and inside the plate (0.0125).
start:
  pose: [0.0083, 0, 0.008992, 1, 0, 0, 0]
goal:
  pose: [0, 0, 0, 1, 0, 0, 0]
