# The paper's cube (part A, side 20, centred at its origin) on a large slab (part B:
# data/models/constructed/slab.obj, x, y in [0, 200.5], top face z = 10.25).
name: cube_on_slab
description: >-
  Cube face flat on the slab, far from its rims; the contact-state graph of every way the cube
  rests on the slab's top face (26 CFs: 6 faces, 12 edges, 8 vertices; 48 edges among them) in
  the region --region-box 50.25,50.25,10.25,150.25,150.25,40.
units: mm
moving: {mesh: ../models/paper/cube.obj}
fixed: {mesh: ../models/constructed/slab.obj}
start:
  pose: [100.25, 100.25, 20.25, 1, 0, 0, 0]    # bottom face z = 10.25 on the slab's top face
goal:
  pose: [100.25, 100.25, 20.25, 1, 0, 0, 0]
