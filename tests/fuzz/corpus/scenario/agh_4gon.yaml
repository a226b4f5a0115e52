# AGH scene_props square peg (part A: 4-gon prism, circumradius 20, half-side 14.1421, length 100,
# axis z) and its hole block (part B: 60 x 60 x 50 block, z in [-25, 25], square through-hole of
# half-side 14.4957). Clearance 0.3536 per side.
name: agh_4gon
description: >-
  Square peg partly inserted and resting against the +x wall of the hole (one f-f contact);
  goal: the assembled identity pose, coaxial with clearance.
units: mm
moving: {mesh: ../models/third_party/agh-scene-props/pegs/4gon_peg.stl}
fixed: {mesh: ../models/third_party/agh-scene-props/holes/4gon_box_t5mm.stl}
# STL stores float32 coordinates: 14.4957 and 14.1421 import as 14.49569988 and 14.14210033, so the
# peg touches the wall at x = 0.35359954833984375 (not the printed 0.3536, which would penetrate by
# 4.5e-7 mm, far beyond the contact tolerance of 1e-9 x the diagonal).
start:
  pose: [0.35359954833984375, 0, 40, 1, 0, 0, 0]   # peg face x = 14.4957 on the hole wall, z in [-10, 90]
goal:
  pose: [0, 0, 0, 1, 0, 0, 0]
