"""Browser test of `cfplan view`: a generated view.html opened in headless Chromium.

Makes a plan, a contact-state graph and samples of a scenario with the cfplan CLI, writes
view.html and scene.glb with `cfplan view`, opens the page from disk (file://, no server) and
asserts from the page itself, through the DevTools protocol and the page's test hook
`window.cfplanViewer`: the meshes in the scene, the plan's frame count, the graph's node count,
the CF and highlighted PCs at a frame, play/pause, A at a graph node's seed after a click, an element name
under the mouse, no JavaScript error; a screenshot that is not blank; and the glTF file loaded
by three.js's GLTFLoader in the same page (nodes, meshes, animation keyframes).

    python3 browser_test.py --cfplan build/apps/cfplan --data data --work DIR [--screenshot PNG]
        [--max-nodes N]
"""

import argparse
import base64
import json
import math
import pathlib
import re
import shutil
import struct
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from cdp import Browser  # noqa: E402
from png_image import decode_png, region_statistics  # noqa: E402

BACKGROUND = (0xF3, 0xF4, 0xF7)  # the 3-D view's clear colour (apps/viewer/src/main.js)
failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def run(*command):
    result = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed ({result.returncode}):\n{result.stderr}")
    return result.stdout


def glb_json(path):
    """The JSON chunk of a GLB file (read independently of the writer and of three.js)."""
    data = path.read_bytes()
    magic, version, length = struct.unpack("<III", data[:12])
    check(magic == 0x46546C67 and version == 2 and length == len(data),
          f"{path.name}: GLB header (magic, version 2, length {len(data)})")
    chunk_length, chunk_type = struct.unpack("<II", data[12:20])
    check(chunk_type == 0x4E4F534A, f"{path.name}: first chunk is JSON")
    return json.loads(data[20:20 + chunk_length])


def make_inputs(cfplan, scenario, work, max_nodes):
    plan, graph, samples = work / "plan.json", work / "graph.json", work / "samples.json"
    limit = [] if max_nodes is None else ["--max-nodes", max_nodes]
    run(cfplan, "plan", scenario, "--seed", 1, "--quiet", "--out", plan)
    run(cfplan, "graph", scenario, "--seed", 1, "--quiet", *limit, "--out", graph)
    run(cfplan, "sample", scenario, "-n", 40, "--seed", 1, "--quiet", "--out", samples)
    view, glb = work / "view.html", work / "scene.glb"
    run(cfplan, "view", scenario, "--plan", plan, "--graph", graph, "--samples", samples,
        "--out", view, "--gltf", glb)
    return (json.loads(plan.read_text()), json.loads(graph.read_text()),
            json.loads(samples.read_text()), view, glb)


def check_scene(browser, plan, graph, samples):
    stats = browser.evaluate("cfplanViewer.stats()")
    # B and A, one InstancedMesh of sample ghosts, and the face highlights of the CF shown.
    shown = browser.evaluate("cfplanViewer.shown()")
    check(stats["parts"] == 2 and stats["samples"] == len(samples["samples"]),
          f"scene: 2 part meshes ({stats['parts']}), {len(samples['samples'])} sample ghosts "
          f"({stats['samples']})")
    faces = {part for pc in shown["cf"].split("+") if pc
             for part, element in zip("AB", pc.split("-")) if element.split(".")[1][0] == "f"}
    expected_meshes = 2 + 1 + len(faces)  # a face highlight per part with a face in the CF
    check(stats["meshes"] == expected_meshes,
          f"scene: {expected_meshes} meshes in the scene graph ({stats['meshes']})")
    check(stats["planFrames"] == len(shown_poses(plan)),
          f"plan: {len(shown_poses(plan))} frames ({stats['planFrames']})")
    check(stats["graphNodes"] == len(graph["nodes"]) and stats["graphEdges"] == len(graph["edges"]),
          f"graph: {len(graph['nodes'])} nodes, {len(graph['edges'])} edges "
          f"({stats['graphNodes']}, {stats['graphEdges']})")
    check(stats["framesRendered"] > 0, f"page rendered {stats['framesRendered']} frames")
    return stats


def same_pose(a, b, tolerance=1e-6):
    sign = 1 if sum(x * y for x, y in zip(a[3:], b[3:])) >= 0 else -1
    return all(abs(x - y) <= tolerance * max(1.0, abs(y)) for x, y in zip(a[:3], b[:3])) and \
        all(abs(x - sign * y) <= tolerance for x, y in zip(a[3:], b[3:]))


def shown_poses(plan):
    """The poses the viewer animates: the dense path (older plan files: the waypoints)."""
    return plan["path"] if "path" in plan else plan["waypoints"]


def check_plan_frames(browser, plan):
    waypoints = shown_poses(plan)
    for k in sorted({0, len(waypoints) // 2, len(waypoints) - 1}):
        frame = browser.evaluate(f"cfplanViewer.setFrame({k})")
        shown = browser.evaluate("cfplanViewer.shown()")
        cf = waypoints[k]["cf"]
        pcs = [pc for pc in cf.split("+") if pc]
        check(frame == k and shown["cf"] == cf and same_pose(shown["poseOfA"], waypoints[k]["pose"]),
              f"plan frame {k}: CF '{cf}' printed and A at the waypoint's pose")
        label = browser.evaluate("document.getElementById('cf-label').textContent")
        check(label == (cf or "(no contact)") and len(shown["pcs"]) == len(pcs),
              f"plan frame {k}: label '{label}', {len(pcs)} PCs")
        check(all(shown["highlights"][part] > 0 for part in "AB") == bool(pcs),
              f"plan frame {k}: PCs highlighted on both parts ({shown['highlights']})")


def check_play_pause(browser):
    """Real clicks on the Play button: the frame advances, a second click pauses."""
    browser.evaluate("cfplanViewer.setFrame(0)")
    button = browser.evaluate("cfplanViewer.elementOnPage('play')")
    browser.click(*button)
    browser.pump(0.4)
    playing, frame = browser.evaluate("[cfplanViewer.playing(), cfplanViewer.frame()]")
    browser.click(*button)
    browser.pump(0.2)
    paused, held = browser.evaluate("[cfplanViewer.playing(), cfplanViewer.frame()]")
    browser.pump(0.3)
    later = browser.evaluate("cfplanViewer.frame()")
    check(frame > 0 and not paused and later == held,
          f"play/pause: frame 0 -> {frame} while playing, held at {held} after pause")


def check_graph_tap(browser, graph):
    for k in (len(graph["nodes"]) - 1, 0):
        x, y = browser.evaluate(f"cfplanViewer.graphNodeOnPage({k})")
        browser.click(x, y)  # a real click on the node in the graph panel
        browser.pump(0.2)
        selected = browser.evaluate("cfplanViewer.graphSelected()")
        shown = browser.evaluate("cfplanViewer.shown()")
        node = graph["nodes"][k]
        check(selected == k and shown["cf"] == node["cf"] and
              same_pose(shown["poseOfA"], node["seed"]),
              f"graph: a click on CF {k} shows A at its seed with CF '{node['cf']}' (selected {selected})")
    selected = browser.evaluate("cfplanViewer.tapGraphNode(1)")
    check(selected == 1, "graph: a tap event on CF 1 selects it")


def check_hover(browser):
    """Moves the real mouse over B's first vertex and the middle of the canvas."""
    names = []
    for target in ("cfplanViewer.project('B', [0, 0, 0])", "[640 - 380 / 2, 400]"):
        x, y = browser.evaluate(target)
        origin = browser.evaluate("cfplanViewer.canvasOrigin()")
        browser.mouse_move(origin[0] + x, origin[1] + y)
        browser.pump(0.3)
        names.append(browser.evaluate("cfplanViewer.tooltip()"))
    counts = browser.evaluate("cfplanViewer.stats().elements")
    kinds = {"v": "vertices", "e": "edges", "f": "faces"}

    def exists(name):  # e.g. "B.f4  (face of l_shape.obj)": an element the part has
        m = re.match(r"^([AB])\.([vef])(\d+) ", name)
        return bool(m) and int(m.group(3)) < counts[m.group(1)][kinds[m.group(2)]]

    check(all(exists(n) for n in names if n) and any(names),
          f"hover: element names under the mouse {names}")


def check_screenshot(browser, path):
    png = browser.screenshot_png()
    path.write_bytes(png)
    image = decode_png(png)
    width, height = image[0], image[1]
    canvas_width = width - 380  # the side panel is 380 px wide (viewer.css)
    colours, covered = region_statistics(image, 0, 0, canvas_width, height, BACKGROUND)
    check(width == 1280 and height == 800, f"screenshot {width}x{height}")
    check(colours > 50 and 0.03 < covered < 0.97,
          f"screenshot not blank: {colours} colours, {covered:.1%} of the 3-D view drawn")


def check_gltf(browser, glb, plan):
    document = glb_json(glb)
    frames = len(shown_poses(plan))
    check(len(document["nodes"]) == 3 and len(document["meshes"]) == 2 and
          len(document.get("animations", [])) == (1 if frames > 1 else 0),
          f"{glb.name}: 3 nodes, 2 meshes, {1 if frames > 1 else 0} animation (JSON chunk)")
    encoded = base64.b64encode(glb.read_bytes()).decode()
    loaded = browser.evaluate(f"cfplanViewer.loadGltf('{encoded}')", await_promise=True)
    # GLTFLoader's scene: its own root group, cfplan's root node, B and A.
    check(loaded["nodes"] == 4 and loaded["meshes"] == 2,
          f"GLTFLoader: 4 objects and 2 meshes ({loaded['nodes']}, {loaded['meshes']})")
    check(loaded["animations"] == 1 and loaded["keyframes"] == frames and
          sorted(loaded["tracks"]) == ["A.position", "A.quaternion"] and
          math.isclose(loaded["duration"], (frames - 1) / 30.0, rel_tol=1e-4),
          f"GLTFLoader: one animation of A with {frames} keyframes ({loaded['keyframes']})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cfplan", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--scenario", default="cube_on_l")
    parser.add_argument("--screenshot", help="also copy the screenshot here")
    parser.add_argument("--chromium", default="chromium")
    parser.add_argument("--max-nodes", type=int, help="graph size (default: cfplan graph's)")
    args = parser.parse_args()
    if shutil.which(args.chromium) is None:
        sys.exit(f"{args.chromium} not found: install Debian's chromium package (scripts/setup.sh)")
    work = pathlib.Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    scenario = pathlib.Path(args.data) / "scenarios" / f"{args.scenario}.yaml"
    plan, graph, samples, view, glb = make_inputs(args.cfplan, scenario, work, args.max_nodes)

    browser = Browser(args.chromium)
    try:
        browser.open_page(view.resolve().as_uri())
        browser.evaluate("new Promise((done) => { const wait = () => window.cfplanViewer && "
                         "cfplanViewer.stats().framesRendered > 2 ? done() : setTimeout(wait, 50); "
                         "wait(); })", await_promise=True)
        check(browser.evaluate("cfplanViewer.ready") is True, "page: viewer started")
        check_scene(browser, plan, graph, samples)
        check_plan_frames(browser, plan)
        check_play_pause(browser)
        check_graph_tap(browser, graph)
        check_hover(browser)
        browser.evaluate("cfplanViewer.setFrame(Math.floor(cfplanViewer.stats().planFrames / 2))")
        browser.pump(0.5)
        check_screenshot(browser, work / "screenshot.png")
        check_gltf(browser, glb, plan)
        browser.pump(0.2)
        errors = browser.page_errors() + browser.evaluate("cfplanViewer.stats().errors")
        check(not errors, f"no JavaScript error logged {errors}")
    finally:
        browser.close()
    if args.screenshot:
        shutil.copyfile(work / "screenshot.png", args.screenshot)
    print(f"{len(failures)} failed" if failures else "all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
