#!/usr/bin/env bash
# Builds cfplan, then identifies the contact formation of the bundled cube-on-L scenario at its
# start and goal poses and inspects the cube model.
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
echo "== cfplan inspect data/models/paper/cube.obj"
"$cfplan" inspect data/models/paper/cube.obj
