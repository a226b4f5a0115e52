# AGH scene_props square peg (part A: 4-gon prism, half-side 14.1421, length 100, axis z, origin
# at its centre) and its hole block (part B: 60 x 60 x 50 block, z in [-25, 25], square
# through-hole of half-side 14.4957): the peg stands on the block's top beside the hole and is
# inserted compliantly.
name: agh_4gon_on_block
description: >-
  Square peg standing upright on the block's top face beside the hole (bottom face flat, one f-f
  contact); goal: the assembled identity pose, coaxial with clearance (no contact: the plan ends
  with one guarded move). Compliant: the peg slides to the rim, tilts over it into the hole and
  slides down the wall.
units: mm
moving: {mesh: ../models/third_party/agh-scene-props/pegs/4gon_peg.stl}
fixed: {mesh: ../models/third_party/agh-scene-props/holes/4gon_box_t5mm.stl}
compliant: true
start:
  pose: [22, 0, 75, 1, 0, 0, 0]   # peg x in [7.86, 36.14] (over the hole's rim at 14.4957), bottom on z = 25
goal:
  pose: [0, 0, 0, 1, 0, 0, 0]
