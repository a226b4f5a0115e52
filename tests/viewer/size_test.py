"""`cfplan view` of every bundled scenario's plan and graph stays under 5 MB.

For each data/scenarios/*.yaml: `cfplan plan` and `cfplan graph` with their defaults (seed 1),
then `cfplan view --plan --graph --out view.html --gltf scene.glb`; asserts each page is under
5 MB and prints a table of the sizes (the README's figures).

    python3 size_test.py --cfplan build/apps/cfplan --data data --work DIR [--max-nodes N]
"""

import argparse
import json
import pathlib
import subprocess
import sys

kLimit = 5_000_000  # bytes


def run(*command):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed ({result.returncode}):\n{result.stderr}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cfplan", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--max-nodes", type=int, help="graph size (default: cfplan graph's)")
    args = parser.parse_args()
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    scenarios = sorted((pathlib.Path(args.data) / "scenarios").glob("*.yaml"))
    if not scenarios:
        sys.exit(f"no scenarios in {args.data}/scenarios")
    graph_limit = [] if args.max_nodes is None else ["--max-nodes", args.max_nodes]
    failed = 0
    print("| scenario | waypoints | graph CFs | view.html | scene.glb |")
    print("|---|---|---|---|---|")
    for scenario in scenarios:
        name = scenario.stem
        plan, graph = work / f"{name}_plan.json", work / f"{name}_graph.json"
        html, glb = work / f"{name}_view.html", work / f"{name}.glb"
        run(args.cfplan, "plan", scenario, "--seed", 1, "--quiet", "--out", plan)
        run(args.cfplan, "graph", scenario, "--seed", 1, "--quiet", *graph_limit, "--out", graph)
        run(args.cfplan, "view", scenario, "--plan", plan, "--graph", graph, "--quiet",
            "--out", html, "--gltf", glb)
        waypoints = len(json.loads(plan.read_text())["waypoints"])
        nodes = len(json.loads(graph.read_text())["nodes"])
        size = html.stat().st_size
        print(f"| {name} | {waypoints} | {nodes} | {size / 1e6:.2f} MB | {glb.stat().st_size / 1e3:.1f} kB |")
        if size >= kLimit:
            print(f"FAIL {html} is {size} bytes, not under {kLimit}")
            failed += 1
    print(f"{len(scenarios) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
