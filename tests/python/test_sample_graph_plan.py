"""Scenario.sample, graph and plan against the CLI on the same seeds, and judged by identify."""

import numpy as np
import pytest

import cfplan
from conftest import pose_text


def test_sample_gives_an_n_by_7_array_equal_to_cfplan_sample(cube_on_l, cli, tmp_path):
    samples = cube_on_l.sample(n=50, seed=7)
    assert samples.shape == (50, 7) and samples.dtype == np.float64
    expected = cli.json_file(tmp_path / "s.json", "sample", cube_on_l.path, "-n", 50, "--seed", 7)
    np.testing.assert_allclose(samples, np.array(expected["samples"]), rtol=0, atol=1e-9)
    for pose in samples:  # every sample is a configuration of the CF, judged independently
        assert cube_on_l.identify(pose)["cf"] == expected["cf"]
    assert not np.array_equal(samples, cube_on_l.sample(n=50, seed=8))
    np.testing.assert_array_equal(samples, cube_on_l.sample(n=50, seed=7))


def test_sample_of_a_named_cf_from_a_seed_pose(cube_on_l):
    cf = "A.f0-B.f4+A.f4-B.f5"
    samples = cube_on_l.sample(n=20, seed=3, cf=cf, seed_pose=[30, 40, 30, 1, 0, 0, 0],
                               strategy="converge")
    assert samples.shape == (20, 7)
    assert {cube_on_l.identify(p)["cf"] for p in samples} == {cf}


def test_sample_errors_carry_the_cli_message(cube_on_l, cli, tmp_path):
    free = [50, 40, 60, 1, 0, 0, 0]
    code, message = cli.error("sample", cube_on_l.path, "-n", 5, "--seed-pose", pose_text(free),
                              "--out", tmp_path / "s.json")
    assert code == 2
    with pytest.raises(cfplan.InputError) as raised:
        cube_on_l.sample(n=5, seed_pose=free)
    assert "does not touch B at" in str(raised.value) and "does not touch B at" in message
    with pytest.raises(cfplan.InputError, match="k: 1.5 is not in"):
        cube_on_l.sample(n=5, k=1.5)
    with pytest.raises(cfplan.InputError, match="strategy|direct"):
        cube_on_l.sample(n=5, strategy="sideways")


def test_graph_equals_cfplan_graph(cube_on_l, cli, tmp_path):
    graph = cube_on_l.graph(max_nodes=20, seed=1)
    expected = cli.json_file(tmp_path / "g.json", "graph", cube_on_l.path, "--max-nodes", 20,
                             "--seed", 1)
    assert [n["cf"] for n in graph["nodes"]] == [n["cf"] for n in expected["nodes"]]
    assert [(e["parent"], e["child"], e["kind"]) for e in graph["edges"]] == [
        (e["parent"], e["child"], e["kind"]) for e in expected["edges"]]
    assert graph["truncated"] == expected["truncated"]
    for node in graph["nodes"]:
        assert node["dof"] == next(n["dof"] for n in expected["nodes"] if n["cf"] == node["cf"])
        assert cube_on_l.identify(node["seed"])["cf"] == node["cf"]
    assert graph["goals"][0] == expected["goal"]["cf"]


def test_graph_goal_without_contact_and_no_walks_is_an_input_error(cube_on_l, cli, tmp_path):
    free = [50, 40, 60, 1, 0, 0, 0]
    code, message = cli.error("graph", cube_on_l.path, "--goal-pose", pose_text(free),
                              "--lmc-walks", 0, "--out", tmp_path / "g.json")
    assert code == 2
    with pytest.raises(cfplan.InputError) as raised:
        cube_on_l.graph(goal_pose=free, lmc_walks=0)
    assert str(raised.value) == message


def test_plan_equals_cfplan_plan(cube_on_l, cli, tmp_path):
    plan = cube_on_l.plan(seed=1)
    expected = cli.json_file(tmp_path / "p.json", "plan", cube_on_l.path, "--seed", 1)
    assert plan["status"] == "ok"
    assert plan["cf_sequence"] == expected["cf_sequence"]
    assert plan["cfs"] == [w["cf"] for w in expected["waypoints"]]
    np.testing.assert_allclose(plan["poses"], [w["pose"] for w in expected["waypoints"]],
                               rtol=0, atol=1e-9)
    np.testing.assert_allclose(plan["poses"][0], cube_on_l.start_pose, atol=1e-9)
    np.testing.assert_allclose(plan["poses"][-1], cube_on_l.goal_pose, atol=1e-9)
    for cf, pose in zip(plan["cfs"], plan["poses"]):
        assert cube_on_l.identify(pose)["cf"] == cf


def test_plan_without_a_solution_raises_no_solution_error(cube_on_l, cli, tmp_path):
    code, _, err = cli.run("plan", cube_on_l.path, "--max-nodes", 1, "--seed", 1,
                           "--out", tmp_path / "p.json")
    assert code == 3
    with pytest.raises(cfplan.NoSolutionError) as raised:
        cube_on_l.plan(max_nodes=1, seed=1)
    assert err.strip().splitlines()[-1] == "cfplan: " + str(raised.value)
    assert not (tmp_path / "p.json").exists()


def test_plan_rejects_a_start_in_the_wrong_place(cube_on_l):
    with pytest.raises(cfplan.InputError, match="start_pose"):
        cube_on_l.plan(start_pose=[50, 40, 30, 0.5, 0, 0, 0])


def test_compliant_plan_stays_in_contact_and_equals_cfplan_plan(data_dir, cli, tmp_path):
    # The scenario says `compliant: true`: the square peg slides from the block's top into the
    # blind hole without leaving contact; every pose of the dense path is judged by identify.
    scenario = cfplan.Scenario.load(str(data_dir / "scenarios" / "blind_hole_peg.yaml"))
    plan = scenario.plan(seed=2)
    expected = cli.json_file(tmp_path / "p.json", "plan", scenario.path, "--seed", 2)
    assert plan["compliant"] and expected["compliant"]
    assert plan["path_cfs"] == [p["cf"] for p in expected["path"]]
    np.testing.assert_allclose(plan["path"], [p["pose"] for p in expected["path"]], rtol=0,
                               atol=1e-9)
    assert [(s["kind"], s["cf"], s["first"], s["last"]) for s in plan["segments"]] == [
        (s["kind"], s["cf"], s["first"], s["last"]) for s in expected["segments"]]
    guarded = set()
    for segment in plan["segments"]:
        if segment["kind"] != "compliant":
            guarded.update(range(segment["first"] + 1, segment["last"] + 1))
    for i, pose in enumerate(plan["path"]):
        found = scenario.identify(pose)
        assert found["locally_valid"] and found["globally_valid"], i
        assert found["cf"] != "" or i in guarded, f"pose {i} touches nothing"
        assert found["cf"] == plan["path_cfs"][i], i
    assert not scenario.plan(seed=2, compliant=False)["compliant"]
