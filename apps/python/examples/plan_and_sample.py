"""cfplan from Python: identify, sample, grow the contact-state graph and plan on cube-on-L.

    PYTHONPATH=build/python /usr/bin/python3 apps/python/examples/plan_and_sample.py \
        [data/scenarios/cube_on_l.yaml]
"""

import pathlib
import sys

import numpy as np

import cfplan

here = pathlib.Path(__file__).resolve()
default = here.parents[3] / "data" / "scenarios" / "cube_on_l.yaml"
scenario = cfplan.Scenario.load(sys.argv[1] if len(sys.argv) > 1 else str(default))
print(f"{scenario.name}: A {scenario.moving['faces']} faces, B {scenario.fixed['faces']} faces")

start = scenario.identify()  # the scenario's start pose
print("start CF:", start["cf"], "dof", start["dof"])

samples = scenario.sample(n=200, seed=7)  # numpy array, shape (200, 7)
print("samples:", samples.shape, "x range", samples[:, 0].min(), "..", samples[:, 0].max())
assert all(scenario.identify(pose)["cf"] == start["cf"] for pose in samples[:20])

graph = scenario.graph(max_nodes=30, seed=1)
dofs = np.bincount([n["dof"]["total"] for n in graph["nodes"]])
print(f"graph: {len(graph['nodes'])} CFs, {len(graph['edges'])} edges; CFs per dof {dofs.tolist()}")

try:
    plan = scenario.plan(seed=1)
    print("plan:", " -> ".join(plan["cf_sequence"]), f"({len(plan['poses'])} waypoints)")
except cfplan.NoSolutionError as error:
    print("no plan:", error)

try:
    scenario.dof("A.f0-B.f99", start["pose"])
except cfplan.InputError as error:  # the same message as the CLI's
    print("bad input:", error)
