# The paper's cube (part A, side 20, centred at its origin) on the L-shaped block (part B: floor
# slab x in [0, 80], z in [0, 20]; wall x in [0, 20], z in [0, 80]; y in [0, 80]).
name: cube_on_l
description: >-
  Cube resting on the floor of the L-shape (one f-f contact); goal: the cube in the corner,
  against the floor and the wall (f-f + f-f).
units: mm
moving: {mesh: ../models/paper/cube.obj}
fixed: {mesh: ../models/paper/l_shape.obj}
start:
  pose: [50, 40, 30, 1, 0, 0, 0]    # bottom face z = 20 on the floor, clear of the wall
goal:
  pose: [30, 40, 30, 1, 0, 0, 0]    # bottom face on the floor, left face x = 20 on the wall
