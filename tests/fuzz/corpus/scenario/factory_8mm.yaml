# Isaac Gym Factory 8 mm rectangular peg, loose fit (part A: 7.964 x 6.910 mm, bevelled vertical
# edges, z in [0, 0.05]) and its hole plate (part B: 25 x 25 x 8.99 mm plate, z in [0, 0.009],
# rectangular through-hole 8.144 x 7.134 mm). Units are metres.
name: factory_8mm
description: >-
  Loose 8 mm peg partly inserted and resting against the +x wall of the hole (one f-f contact);
  goal: the assembled identity pose (peg bottom flush with the plate bottom).
units: m
moving: {mesh: ../models/third_party/isaacgymenvs-factory/factory_rectangular_peg_8mm_loose_subdiv_3x.obj}
fixed: {mesh: ../models/third_party/isaacgymenvs-factory/factory_rectangular_hole_8mm_subdiv_3x.obj}
# The importer (assimp) reads coordinates as float32: 0.004072 and 0.003982 import as
# 0.00407199981 and 0.00398200005, so the peg touches the wall at x = 8.999975398182869e-05.
start:
  pose: [8.999975398182869e-05, 0, 0.004, 1, 0, 0, 0]   # peg face x = 0.004072 on the hole wall
goal:
  pose: [0, 0, 0, 1, 0, 0, 0]
