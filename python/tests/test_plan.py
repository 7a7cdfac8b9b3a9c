"""mog.plan: the planner (Alg. 2) and its baselines, as `mog plan`."""

import pytest

import mog
from conftest import SCENES, assert_fields_match, without_timing


def test_plan_is_the_cli_plan(scene, cli_json):
    p = mog.plan(scene, group=None, method="gp", seed=0, threads=1)
    expected = cli_json("plan")
    assert without_timing(p.to_dict()) == without_timing(expected)
    assert_fields_match(p, p.to_dict())
    assert p.found and len(p.grasp) == 3 and p.simulated >= 1
    assert p.simulation.verdict == "success"
    assert p.planning_time_s >= p.candidates_time_s > 0
    assert len(p.simulation_times_s) == p.simulated


def test_object_orientations_as_the_cli(cli_json):
    path = SCENES / "three_in_a_row.json"
    p = mog.plan(mog.Scene.load(str(path)), object_orientations=True)
    assert without_timing(p.to_dict()) == without_timing(cli_json("plan", "--scene", path, "--object-orientations"))
    c = mog.candidates(mog.Scene.load(str(path)), object_orientations=True)
    assert c.object_orientations and c.orientations == 7
    assert c.generated > mog.candidates(mog.Scene.load(str(path))).generated


@pytest.mark.parametrize("method", ["gp", "rand-phys", "rank-phys", "rand-fil-phys"])
def test_every_method_on_a_file_scene(method, cli_json):
    path = SCENES / "three_in_a_row.json"
    p = mog.plan(mog.Scene.load(str(path)), method=method, seed=3)
    expected = cli_json("plan", "--scene", path, "--method", method, "--seed", 3)
    assert without_timing(p.to_dict()) == without_timing(expected)
    assert p.method == method


def test_threads_do_not_change_the_answer(scene):
    one = mog.plan(scene, method="rand-phys", seed=5, threads=1)
    two = mog.plan(scene, method="rand-phys", seed=5, threads=2)
    assert without_timing(one.to_dict()) == without_timing(two.to_dict())


def test_group_and_not_found(scene):
    p = mog.plan(scene, group=["pentagon", "rect"])
    assert p.group == ["pentagon", "rect"]
    wide = mog.Scene.from_dict({"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 0]},
                                            {"id": "b", "shape": "r_1", "pose": [0.2, 0, 0]}]})
    q = mog.plan(wide)
    assert not q.found and q.grasp is None and q.simulation is None and q.rank is None
    assert q.to_dict()["grasp"] is None
