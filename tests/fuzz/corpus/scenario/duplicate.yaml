moving: {mesh: ../models/paper/cube.obj}
fixed: {mesh: ../models/paper/l_shape.obj}
start: {pose: [1,2,3,1,0,0,0]}
start: {pose: [1,2,3,1,0,0,0]}
