"""Scenario.load, identify and dof against the CLI (same library, same answers and messages)."""

import numpy as np
import pytest

import cfplan
from conftest import pose_text


def test_load_reads_the_scenario_and_its_parts(cube_on_l, cli, data_dir):
    assert cube_on_l.name == "cube_on_l"
    assert cube_on_l.units == "mm"
    assert cube_on_l.path.endswith("cube_on_l.yaml")
    for key, mesh in (("moving", "paper/cube.obj"), ("fixed", "paper/l_shape.obj")):
        part = getattr(cube_on_l, key)
        inspected = cli.json("inspect", data_dir / "models" / mesh, "--json")
        counts = inspected["counts"]
        assert (part["faces"], part["edges"], part["vertices"]) == (
            counts["faces"], counts["edges"], counts["vertices"])
    assert cube_on_l.start_pose.shape == (7,)
    assert cube_on_l.goal_pose is not None


def test_load_errors_carry_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nmoving: {mesh: nowhere.obj}\nfixed: {mesh: nowhere.obj}\n")
    code, message = cli.error("identify", bad)
    assert code == 2
    with pytest.raises(cfplan.InputError) as raised:
        cfplan.Scenario.load(str(bad))
    assert str(raised.value) == message
    assert isinstance(raised.value, ValueError)


@pytest.mark.parametrize("pose", [None, [30, 40, 30, 1, 0, 0, 0], [50, 40, 60, 1, 0, 0, 0]])
def test_identify_matches_cfplan_identify(cube_on_l, cli, pose):
    result = cube_on_l.identify(pose)
    args = ["identify", cube_on_l.path, "--json"] + ([] if pose is None else ["--pose", pose_text(pose)])
    expected = cli.json(*args)
    for key in ("cf", "pcs", "dof", "degenerate", "locally_valid", "globally_valid"):
        assert result[key] == expected[key], key
    np.testing.assert_allclose(result["pose"], expected["pose"], rtol=0, atol=1e-12)


def test_identify_rejects_a_bad_pose_like_the_cli(cube_on_l, cli):
    code, message = cli.error("identify", cube_on_l.path, "--pose", "0,0,0,2,0,0,0")
    assert code == 2
    with pytest.raises(cfplan.InputError) as raised:
        cube_on_l.identify([0, 0, 0, 2, 0, 0, 0])
    # The library's words after the argument's name (the CLI says --pose, Python pose).
    assert str(raised.value).split(":", 1)[1] == message.split(":", 1)[1]
    with pytest.raises(cfplan.InputError, match="7 numbers"):
        cube_on_l.identify([1, 2, 3])


def test_dof_matches_cfplan_dof(cube_on_l, cli):
    for cf, pose in (("A.f0-B.f4", [50, 40, 30, 1, 0, 0, 0]),
                     ("A.f0-B.f4+A.f4-B.f5", [30, 40, 30, 1, 0, 0, 0])):
        expected = cli.json("dof", cube_on_l.path, "--cf", cf, "--pose", pose_text(pose), "--json")
        assert cube_on_l.dof(cf, pose) == expected["dof"]
    assert cube_on_l.dof("A.f0-B.f4", np.array([50.0, 40, 30, 1, 0, 0, 0])) == {
        "total": 3, "t": 2, "r": 1}


def test_dof_rejects_an_element_that_does_not_exist(cube_on_l, cli):
    code, message = cli.error("dof", cube_on_l.path, "--cf", "A.f99-B.f4", "--pose", "50,40,30,1,0,0,0")
    assert code == 2
    with pytest.raises(cfplan.InputError) as raised:
        cube_on_l.dof("A.f99-B.f4", [50, 40, 30, 1, 0, 0, 0])
    assert "f99" in str(raised.value)
    assert message.endswith(str(raised.value).split(": ", 1)[1])
