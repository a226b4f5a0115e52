moving: &part
  mesh: ../models/paper/cube.obj
fixed:
  mesh: ../models/paper/l_shape.obj
description: &d "x"
name: *d
goal:
  cf: A.f0-B.f4+A.f4-B.f5
