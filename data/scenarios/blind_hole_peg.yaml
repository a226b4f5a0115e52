# A square peg (part A: ../models/constructed/blind_hole_square_peg.obj, side 19.8, length 30.3,
# origin at its bottom centre) and a block with a blind square hole (part B:
# ../models/constructed/blind_hole_block.obj: 60.3 x 50.7 x 20.1, hole x in [19.75, 40.6],
# y in [15.3, 35.4], floor at z = 7.85). Clearance 0.525 per side along x, 0.15 along y. Units mm.
name: blind_hole_peg
description: >-
  Square peg standing on the block's top face beside the blind hole (bottom face flat); goal:
  seated on the hole's floor in its middle (bottom face flat on the floor). Compliant.
units: mm
moving: {mesh: ../models/constructed/blind_hole_square_peg.obj}
fixed: {mesh: ../models/constructed/blind_hole_block.obj}
compliant: true
start:
  pose: [51, 25.35, 20.1, 1, 0, 0, 0]   # peg x in [41.1, 60.9]: beside the hole (x <= 40.6)
goal:
  pose: [30.175, 25.35, 7.85, 1, 0, 0, 0]   # seated in the middle of the hole
