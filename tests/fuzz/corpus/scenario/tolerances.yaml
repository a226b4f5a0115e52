name: t
units: mm
moving: {mesh: ../models/paper/cube.obj, pose: [0,0,0,1,0,0,0], scale: 1}
fixed: {mesh: ../models/paper/l_shape.obj}
start: {pose: [50, 40, 30, 1, 0, 0, 0], cf: "A.f0-B.f4"}
goal: {pose: [30, 40, 30, 1, 0, 0, 0]}
tolerance: {contact: 1e-9, import: 1e-5, angle: 1e-9}
