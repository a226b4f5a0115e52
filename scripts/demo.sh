#!/usr/bin/env bash
# Builds cfplan, identifies the contact formation of the bundled cube-on-L scenario at two poses,
# samples contact configurations of it (one and two PCs) and of the AGH square peg on its hole's
# wall (JSON + VRML in build/demo/), builds the contact-state graph from the scenario's goal CF
# (JSON, DOT, GraphML in build/demo/), plans, shows plan, graph and samples in one HTML page
# (cfplan view, with a glTF file) and inspects the cube model.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cfplan=build/apps/cfplan

echo "== cfplan identify data/scenarios/cube_on_l.yaml   (start pose: cube resting on the floor)"
"$cfplan" identify data/scenarios/cube_on_l.yaml
echo
echo "== cfplan identify data/scenarios/cube_on_l.yaml --pose 30,40,30,1,0,0,0   (cube in the corner)"
"$cfplan" identify data/scenarios/cube_on_l.yaml --pose 30,40,30,1,0,0,0
echo
echo "== cfplan dof data/scenarios/cube_on_l.yaml --json"
"$cfplan" dof data/scenarios/cube_on_l.yaml --json
echo
mkdir -p build/demo
echo "== cfplan sample data/scenarios/cube_on_l.yaml -n 1000 --seed 1   (CF at the start pose: f-f)"
"$cfplan" sample data/scenarios/cube_on_l.yaml -n 1000 --seed 1 \
  --out build/demo/cube_floor.json --vrml build/demo/cube_floor.wrl
echo
echo "== cfplan sample data/scenarios/cube_on_l.yaml --seed-pose 30,40,30,1,0,0,0 -n 1000 --strategy converge   (f-f + f-f)"
"$cfplan" sample data/scenarios/cube_on_l.yaml --seed-pose 30,40,30,1,0,0,0 -n 1000 --seed 1 \
  --strategy converge --out build/demo/cube_corner.json --vrml build/demo/cube_corner.wrl
echo
echo "== cfplan sample data/scenarios/agh_4gon.yaml -n 1000 --seed 1   (square peg on the hole's wall)"
"$cfplan" sample data/scenarios/agh_4gon.yaml -n 1000 --seed 1 \
  --out build/demo/agh_peg_wall.json --vrml build/demo/agh_peg_wall.wrl
echo
echo "== cfplan graph data/scenarios/cube_on_l.yaml   (contact-state graph from the goal: the cube in the corner)"
"$cfplan" graph data/scenarios/cube_on_l.yaml --seed 1 --out build/demo/cube_on_l_graph.json \
  --dot build/demo/cube_on_l_graph.dot --graphml build/demo/cube_on_l_graph.graphml \
  > build/demo/cube_on_l_graph.txt
head -12 build/demo/cube_on_l_graph.txt
echo "   ... (every CF in build/demo/cube_on_l_graph.txt, .json, .dot, .graphml)"
echo
echo "== cfplan graph data/scenarios/agh_4gon.yaml --max-nodes 40   (goal without contact: the peg seated; goal CFs by guarded motions)"
"$cfplan" graph data/scenarios/agh_4gon.yaml --seed 1 --max-nodes 40 \
  --out build/demo/agh_graph.json > build/demo/agh_graph.txt
head -4 build/demo/agh_graph.txt
echo
echo "== cfplan plan data/scenarios/cube_on_l.yaml   (the cube slides on the floor into the corner)"
"$cfplan" plan data/scenarios/cube_on_l.yaml --seed 1 --out build/demo/cube_on_l_plan.json \
  --vrml build/demo/cube_on_l_plan.wrl
echo "   (waypoints in build/demo/cube_on_l_plan.json, animation frames in .wrl)"
echo
echo "== cfplan plan data/scenarios/agh_4gon.yaml   (square peg from the hole's wall to seated)"
"$cfplan" plan data/scenarios/agh_4gon.yaml --seed 1 --out build/demo/agh_plan.json \
  --vrml build/demo/agh_plan.wrl
echo
echo "== cfplan view data/scenarios/cube_on_l.yaml   (the plan, graph and samples above in one HTML page, and glTF)"
"$cfplan" view data/scenarios/cube_on_l.yaml --plan build/demo/cube_on_l_plan.json \
  --graph build/demo/cube_on_l_graph.json --samples build/demo/cube_floor.json \
  --out build/demo/cube_on_l_view.html --gltf build/demo/cube_on_l_plan.glb
echo "   (open build/demo/cube_on_l_view.html in a browser; the .glb in Blender)"
echo
echo "== cfplan inspect data/models/paper/cube.obj"
"$cfplan" inspect data/models/paper/cube.obj
