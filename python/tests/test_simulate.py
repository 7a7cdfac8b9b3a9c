"""mog.simulate: one grasp in MuJoCo, with frames; the replay page of simulations."""

import json
import re

import numpy as np

import mog
from conftest import assert_fields_match, without_timing

GRASP = (0.003646, -0.009775, 1.795196)


def test_simulation_is_the_cli_simulation(scene, cli_json):
    s = mog.simulate(scene, GRASP)
    expected = cli_json("check", "--grasp", ",".join(map(str, GRASP)), "--simulate")["simulation"]
    assert without_timing(s.to_dict()) == without_timing(expected)
    assert_fields_match(s, s.to_dict())
    assert s.success and s.verdict == "success" and s.frames == []
    assert s.grasp == GRASP and s.group == scene.ids


def test_frames(scene):
    s = mog.simulate(scene, GRASP, frames=True)
    assert len(s.frames) > 5
    first, last = s.frames[0], s.frames[-1]
    assert first.poses.shape == (3, 3) and first.heights.shape == (3,)
    assert first.phase == "close" and last.phase == "lift"
    assert [f.time_s for f in s.frames] == sorted(f.time_s for f in s.frames)
    assert last.lift > 0.005 and np.all(last.heights > 0.005)  # lifted with the gripper
    assert first.left_jaw_travel < last.left_jaw_travel
    assert np.allclose(last.poses, [s.final_poses[i] for i in scene.ids], atol=1e-3)
    # frames do not change the verdict
    assert without_timing(s.to_dict()) == without_timing(mog.simulate(scene, GRASP).to_dict())


def test_group_and_criterion(scene):
    s = mog.simulate(scene, GRASP, group=["thin"], criterion="gap")
    assert s.criterion == "gap" and s.group == ["thin"]
    miss = mog.simulate(scene, (0.2, 0.2, 0.0))
    assert miss.verdict == "failure" and miss.reason and miss.failure not in ("", "none")


def replay_data(html):
    m = re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', html, re.S)
    return json.loads(m.group(1))


def test_replay_page_of_one_and_of_several(scene):
    s = mog.simulate(scene, GRASP, frames=True)
    one = replay_data(mog.replay_html(s, title="one"))
    assert one["format"] == "mog-replay" and one["title"] == "one"
    assert len(one["episodes"]) == 1 and len(one["episodes"][0]["frames"]) == len(s.frames)
    assert one["episodes"][0]["fates"] == ["picked", "picked", "picked"]
    # a run over a changing table: the second attempt sees one object fewer
    smaller = mog.Scene.from_dict({**scene.to_dict(), "objects": scene.to_dict()["objects"][1:]})
    t = mog.simulate(smaller, (0.0, 0.3, 0.0))
    run = replay_data(mog.replay_html([s, t]))
    assert [len(e["objects"]) for e in run["episodes"]] == [3, 2]
    assert len(run["objects"]) == 3  # the same objects, not copies
    assert run["episodes"][1]["objects"] == [1, 2]
    assert run["episodes"][1]["outcome"] == "failure"
    assert len(run["episodes"][1]["frames"]) == 2  # no frames recorded: before and after


def test_timing_keys_name_the_measured_times_only():
    keys = set(mog.timing_keys())
    assert {"wall_time_s", "planning_time_s", "pph"} <= keys
    assert "sim_time_s" not in keys and "motion_time_s" not in keys  # simulated and modelled times are results
    s = mog.simulate(mog.Scene.default(), GRASP)
    assert "wall_time_s" in s.to_dict() and "sim_time_s" in s.to_dict()
