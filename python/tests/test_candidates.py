"""mog.candidates: numpy arrays over the candidates `mog candidates` lists."""

import numpy as np
import pytest

import mog
from conftest import assert_fields_match, without_timing


def test_arrays_follow_the_cli_list(scene, cli_json):
    cs = mog.candidates(scene)
    expected = cli_json("candidates")
    n = len(expected["candidates"])
    assert len(cs) == n == expected["generated"]
    assert cs.grasps.shape == (n, 3) and cs.grasps.dtype == np.float64
    assert cs.total_area.shape == (n,) and cs.h0.shape == (n,)
    assert cs.area_table.shape == (n, 3)
    assert len(cs.reasons) == n
    assert cs.grasps.tolist() == [c["grasp"] for c in expected["candidates"]]
    assert cs.total_area.tolist() == [c["total_area"] for c in expected["candidates"]]
    assert cs.h0.tolist() == [c["h0"] for c in expected["candidates"]]
    assert cs.reasons == [c["reason"] for c in expected["candidates"]]
    assert cs.area_table.tolist() == [list(c["areas"].values()) for c in expected["candidates"]]
    assert without_timing(cs.to_dict()) == without_timing(expected)
    assert_fields_match(cs, {k: v for k, v in cs.to_dict().items()})


def test_ranked_by_total_area_then_colliding(scene):
    cs = mog.candidates(scene, ranking="area")
    free = cs.collision_free
    assert np.all(np.diff(cs.total_area[:free]) <= 0)
    assert all(r != "collision" for r in cs.reasons[:free])
    assert all(r == "collision" for r in cs.reasons[free:])
    assert cs.admissible == cs.reasons.count("admissible") > 0


def test_arrays_are_read_only_views_that_outlive_the_result(scene):
    g = mog.candidates(scene).grasps  # the result object is gone; the array keeps it alive
    with pytest.raises(ValueError):
        g[0, 0] = 1.0
    assert np.isfinite(g).all() and g.shape[1] == 3


def test_candidate_objects(scene):
    cs = mog.candidates(scene, group="pentagon,thin")
    assert cs.group == ["pentagon", "thin"]
    c = cs[0]
    assert c.grasp == tuple(cs.grasps[0]) and c.reason == cs.reasons[0]
    assert set(c.areas) == {"pentagon", "thin"}
    assert cs[-1].to_dict() == cs.to_dict()["candidates"][-1]
    assert [x.to_dict() for x in cs.candidates] == cs.to_dict()["candidates"]
    with pytest.raises(IndexError):
        cs[len(cs)]


def test_options_and_determinism(scene, cli_json):
    a = mog.candidates(scene, positions=30, orientations=5, scheme="random", seed=7)
    b = mog.candidates(scene, positions=30, orientations=5, scheme="random", seed=7)
    c = mog.candidates(scene, positions=30, orientations=5, scheme="random", seed=8)
    assert np.array_equal(a.grasps, b.grasps) and not np.array_equal(a.grasps, c.grasps)
    assert a.scheme == "random" and a.orientations == 5
    expected = cli_json("candidates", "--positions", 30, "--orientations", 5, "--scheme", "random", "--seed", 7)
    assert without_timing(a.to_dict()) == without_timing(expected)


def test_predicted_ranking_puts_admissible_candidates_first_by_predicted_success(scene):
    cs = mog.candidates(scene)
    assert cs.ranking == "predicted"
    admissible = [c for c in cs.candidates if c.reason == "admissible"]
    assert admissible and all(c.predicted_success is not None for c in admissible)
    assert cs.reasons[: len(admissible)] == ["admissible"] * len(admissible)
    p = [c.predicted_success for c in admissible]
    assert p == sorted(p, reverse=True)
    assert all(0.0 <= x <= 1.0 for x in p)


def test_unknown_ranking_and_bad_pose_sigma_are_value_errors(scene):
    with pytest.raises(ValueError, match="ranking"):
        mog.candidates(scene, ranking="best")
    with pytest.raises(ValueError, match="pose_sigma"):
        mog.plan(scene, pose_sigma=(0.001,))
    with pytest.raises(ValueError, match="pose_sigma"):
        mog.plan(scene, pose_sigma=(-0.001, 0.01))
