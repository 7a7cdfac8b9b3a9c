"""mog.pick: the picking system in the simulated cell, as `mog pick`; mog.Scene.generate, as
`mog scene generate`; the replay page of a run."""

import json
import math
import re

import pytest

import mog
from conftest import assert_fields_match, without_timing


@pytest.fixture(scope="module")
def table():
    return mog.Scene.generate("paper-table", seed=1, objects=6)


@pytest.fixture(scope="module")
def recorded(table):
    return mog.pick(table, max_attempts=4, record=True)


def test_generate_is_the_cli_generate(cli_json):
    for preset, seed, objects, extra in (("paper-table", 3, 8, {}), ("paper-group", 2, 5, {}),
                                         ("paper-table", 4, 10, {"layout": "scatter", "clusters": 2})):
        flags = ["scene", "generate", "--preset", preset, "--seed", seed, "--objects", objects]
        for k, v in extra.items():
            flags += [f"--{k}", v]
        expected = cli_json(*flags)
        del expected["name"], expected["description"]
        assert mog.Scene.generate(preset, seed=seed, objects=objects, **extra).to_dict() == expected
    assert len(mog.Scene.generate()) == 33  # the paper's table
    assert len(mog.Scene.generate("paper-group")) == 3


def test_pick_is_the_cli_pick(table, tmp_path, cli_json):
    path = tmp_path / "table.json"
    table.save(str(path))
    expected = cli_json("pick", "--scene", path, "--max-attempts", 4, "--seed", 2, "--quiet")
    run = mog.pick(table, max_attempts=4, seed=2)
    d = run.to_dict()
    assert without_timing(d) == without_timing(expected)
    assert_fields_match(run, d)
    assert run.attempts == len(run.attempts_log) > 0
    assert run.objects_picked == len(run.picked)
    assert isinstance(run.attempts_log[0], mog.Attempt) and isinstance(run.attempts_log[0].execution, mog.Execution)
    # without record nothing heavy is kept
    assert run.attempts_log[0].table is None and run.attempts_log[0].execution.frames == [] and run.final_table is None


def test_multi_push_pushes_two_cubes_together_as_the_cli_does(tmp_path, cli_json):
    scene = mog.Scene.from_dict({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
                                             {"id": "b", "shape": "small_yellow_cube", "pose": [0.06, 0.03, 0.3]}]})
    run = mog.pick(scene, mode="multi+push")
    assert run.mode == "multi+push" and run.pushes == 1 and run.attempts == 1 and run.objects_picked == 2
    push, grasp = run.attempts_log
    assert push.pushed == "b" and set(push.push) == {"start", "direction", "length"}
    assert push.outcome == "pushed" and push.group == ["a", "b"]
    assert grasp.push is None and grasp.pushed is None and sorted(grasp.picked) == ["a", "b"]
    assert run.push_time_s > push.motion_time_s > 4.0
    path = tmp_path / "two.json"
    scene.save(str(path))
    assert without_timing(run.to_dict()) == without_timing(cli_json("pick", "--scene", path, "--mode", "multi+push", "--quiet"))
    assert run.options["planner"]["friction_model"] == "frictional"
    assert run.options["planner"]["object_orientations"] is True
    paper = mog.pick(scene, mode="multi+push", friction_model="frictionless")
    assert paper.options["planner"]["friction_model"] == "frictionless"
    assert without_timing(paper.to_dict()) == without_timing(
        cli_json("pick", "--scene", path, "--mode", "multi+push", "--friction-model", "frictionless", "--quiet"))
    assert mog.pick(scene, mode="multi").options["planner"]["friction_model"] == "frictionless"


def test_object_orientations_as_the_cli(tmp_path, cli_json):
    # a stack of five plates lying along y: the paper's system closes along the objects'
    # own direction only when told to, as `mog pick --object-orientations`.
    plates = [{"id": k, "shape": "r_1", "pose": [0, 0.015 * i, 0]} for i, k in enumerate("abcde")]
    scene = mog.Scene.from_dict({"objects": plates})
    path = tmp_path / "stack.json"
    scene.save(str(path))
    own = mog.pick(scene, mode="multi", object_orientations=True)
    assert own.options["planner"]["object_orientations"] is True
    assert without_timing(own.to_dict()) == without_timing(
        cli_json("pick", "--scene", path, "--mode", "multi", "--object-orientations", "--quiet"))
    assert mog.pick(scene, mode="multi").options["planner"]["object_orientations"] is False
    assert own.attempts_log[0].objects_picked == 5 and own.attempts == 1
    picker = mog.Picker("multi", object_orientations=True)
    step = picker.next(scene)
    assert step.grasp == own.attempts_log[0].grasp
    assert mog.Picker("multi").next(scene).grasp != step.grasp


def test_the_default_table_and_the_options(cli_json):
    run = mog.pick(mode="single", max_attempts=1, seed=5, pose_noise=(0.001, 0.017), motion_time=12.0)
    assert run.objects_total == 33 and run.attempts == 1 and run.mode == "single"
    assert run.options["pose_noise"] == [0.001, 0.017] and run.options["motion_time_s"] == 12.0
    expected = cli_json("pick", "--mode", "single", "--max-attempts", 1, "--seed", 5, "--pose-noise", "0.001,0.017",
                        "--motion-time", 12, "--quiet")
    assert without_timing(run.to_dict()) == without_timing(expected)


def test_the_same_seed_gives_the_same_run_with_any_thread_count(table):
    one = mog.pick(table, max_attempts=3, seed=4, pose_noise=(0.001, 0.01), threads=1)
    two = mog.pick(table, max_attempts=3, seed=4, pose_noise=(0.001, 0.01), threads=2)
    assert without_timing(one.to_dict()) == without_timing(two.to_dict())


def test_a_recorded_run_keeps_tables_and_frames(recorded, table):
    first = recorded.attempts_log[0]
    assert first.table.to_dict() == table.to_dict()
    assert first.observed is not None and len(first.observed) == len(table)
    frames = first.execution.frames
    assert len(frames) > 20 and {f.phase for f in frames} >= {"close", "lift", "carry", "settle"}
    assert frames[0].gripper_offset == (0.0, 0.0) and frames[0].poses.shape == (len(table), 3)
    if first.outcome == "picked":  # carried to the bin, 0.45 m along x from the table's centre
        dx, dy = frames[-1].gripper_offset
        assert math.isclose(first.grasp[0] + dx, 0.45, abs_tol=1e-3) and math.isclose(first.grasp[1] + dy, 0.0, abs_tol=1e-3)
    later = recorded.attempts_log[1].table
    assert set(later.ids) == set(table.ids) - set(first.picked) - set(first.execution.fell_off)
    assert recorded.final_table is not None and recorded.final_table.ids == recorded.objects_left
    # recording changes nothing in the run
    assert without_timing(recorded.to_dict()) == without_timing(mog.pick(table, max_attempts=4).to_dict())


def replay_data(html):
    return json.loads(re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', html, re.S).group(1))


def test_the_replay_page_of_a_run(recorded):
    html = mog.replay_html(recorded, title="six objects")
    data = replay_data(html)
    assert data["version"] == 2 and data["title"] == "six objects" and data["speed"] == 0.5
    assert data["cell"]["bin"]["center"] == [0.45, 0.0]
    assert [e["label"] for e in data["episodes"]] == [f"attempt {a.attempt}" for a in recorded.attempts_log]
    assert [e["outcome"] for e in data["episodes"]] == [a.outcome for a in recorded.attempts_log]
    ids = [o["id"] for o in data["objects"]]
    for e, a in zip(data["episodes"], recorded.attempts_log):
        assert [ids[o] for o in e["objects"]] == a.table.ids
        assert sorted(ids[e["objects"][i]] for i in e["group"]) == a.group
        assert sorted(ids[o] for o, f in zip(e["objects"], e["fates"]) if f == "picked") == sorted(a.picked)
    assert mog.replay_html(recorded).count("<html") == 1
    assert replay_data(mog.replay_html(recorded))["title"] == "multi-object picking"


def test_an_unrecorded_run_has_no_replay(table):
    run = mog.pick(table, max_attempts=1)
    with pytest.raises(ValueError, match=r"^simulations: the picking run was not recorded; run mog.pick\(\.\.\., record=True\)$"):
        mog.replay_html(run)


def cli_message(stderr):
    assert stderr.startswith("mog: error: "), stderr
    return stderr[len("mog: error: "):].rstrip("\n")


@pytest.mark.parametrize("flags,kwargs", [
    (["--pose-noise", "1,0"], {"pose_noise": (1, 0)}),
    (["--pose-noise", "0,7"], {"pose_noise": (0, 7)}),
    (["--seed", "-1"], {"seed": -1}),
])
def test_argument_errors_are_the_cli_messages(flags, kwargs, cli, table):
    code, _, err = cli("pick", *flags)
    assert code == 2
    with pytest.raises(ValueError) as e:
        mog.pick(table, **kwargs)
    flag = flags[0]
    assert str(e.value) == cli_message(err).replace(flag + ":", flag[2:].replace("-", "_") + ":", 1)


def test_a_table_the_cell_cannot_hold_is_the_cli_message(cli, tmp_path):
    path = tmp_path / "off.json"
    path.write_text('{"objects": [{"id": "a", "shape": "r_1", "pose": [0.5, 0, 0]}]}')
    _, _, err = cli("pick", "--scene", path)
    with pytest.raises(ValueError) as e:
        mog.pick(mog.Scene.load(str(path)))
    assert str(e.value) == cli_message(err)


def test_other_argument_errors(table):
    with pytest.raises(ValueError, match='^mode: unknown mode "both" \\(known: multi, single, multi\\+push\\)$'):
        mog.pick(table, mode="both")
    with pytest.raises(ValueError, match=r'^friction_model: unknown friction model "sticky" \(known: frictionless, frictional\)$'):
        mog.pick(table, friction_model="sticky")
    with pytest.raises(ValueError, match=r"^criterion: is set by the frictional model \(lift-frictional\), which multi\+push"):
        mog.pick(table, mode="multi+push", criterion="gap")
    with pytest.raises(ValueError, match=r"^max_attempts: must be in \[1, 100000\], got 0$"):
        mog.pick(table, max_attempts=0)
    with pytest.raises(ValueError, match=r"^motion_time: must be in \[0, 3600\], got -1$"):
        mog.pick(table, motion_time=-1)
    with pytest.raises(ValueError, match=r"^threads: must be in \[1, 256\], got 0$"):
        mog.pick(table, threads=0)
    with pytest.raises(ValueError, match=r"^arm_speed: must be in \[0.01, 5\], got nan$"):
        mog.pick(table, arm_speed=float("nan"))
    with pytest.raises(ValueError, match=r"^plant_jaw_friction: must be in \[0, 5\], got 6$"):
        mog.pick(table, plant_jaw_friction=6)
    with pytest.raises(ValueError, match=r"^pose_noise: expected \(sigma_xy, sigma_theta\)"):
        mog.pick(table, pose_noise=(0.001,))
    with pytest.raises(ValueError, match=r"^pose_noise: expected numbers"):
        mog.pick(table, pose_noise=(0.001, "x"))
    with pytest.raises(ValueError, match='^criterion: unknown criterion "drop"'):
        mog.pick(table, criterion="drop")


@pytest.mark.parametrize("flags,kwargs", [
    (["--objects", "40"], {"objects": 40}),
    (["--preset", "paper-group", "--objects", "9"], {"preset": "paper-group", "objects": 9}),
    (["--objects", "3", "--clusters", "4"], {"objects": 3, "clusters": 4}),
    (["--seed", "x"], {"seed": "x"}),
])
def test_generate_errors_are_the_cli_messages(flags, kwargs, cli):
    args = ["scene", "generate"] + ([] if "--preset" in flags else ["--preset", "paper-table"]) + flags
    code, _, err = cli(*args)
    assert code == 2
    with pytest.raises(ValueError) as e:
        mog.Scene.generate(**kwargs)
    message = cli_message(err)
    flag = next(f for f in flags if f.startswith("--") and f[2:] + ":" in message)
    expected = message.replace(flag + ":", flag[2:] + ":", 1)
    if flag == "--seed":  # the CLI reads text, the module an integer
        assert str(e.value).startswith("seed: expected a non-negative integer")
    else:
        assert str(e.value) == expected
    with pytest.raises(ValueError, match='^preset: unknown preset "paper-bin"'):
        mog.Scene.generate("paper-bin")
    with pytest.raises(ValueError, match='^layout: unknown layout "ring"'):
        mog.Scene.generate(layout="ring")


def test_the_planner_told_the_pose_error_is_the_cli_run(table, cli_json, tmp_path):
    path = tmp_path / "table.json"
    table.save(str(path))
    run = mog.pick(table, max_attempts=3, pose_noise=(0.001, 0.0175), pose_sigma=(0.001, 0.0175), seed=4)
    expected = cli_json("pick", "--scene", path, "--max-attempts", 3, "--pose-noise", "0.001,0.0175",
                        "--pose-sigma", "0.001,0.0175", "--seed", 4, "--quiet")
    assert without_timing(run.to_dict()) == without_timing(expected)
    with pytest.raises(ValueError, match="pose_sigma"):
        mog.pick(table, pose_sigma=(0.001, -1.0))
    with pytest.raises(ValueError, match="ranking"):
        mog.pick(table, ranking="luck")


def test_picking_from_rendered_frames_is_the_cli_run(table, cli_json, tmp_path):
    path = tmp_path / "table.json"
    table.save(str(path))
    run = mog.pick(table, max_attempts=2, perception="rgbd", seed=3)
    expected = cli_json("pick", "--scene", path, "--max-attempts", 2, "--perception", "rgbd", "--seed", 3, "--quiet")
    assert without_timing(run.to_dict()) == without_timing(expected)
    assert run.options["perception"]["camera"]["width"] == 640
    assert run.attempts >= 1 and run.successful_attempts >= 1
    with pytest.raises(ValueError, match="^pose_noise: is the other camera model"):
        mog.pick(table, perception="rgbd", pose_noise=(0.001, 0.01))
    with pytest.raises(ValueError, match="^perception: must be"):
        mog.pick(table, perception="lidar")
    with pytest.raises(ValueError, match="^camera: is the RGB-D camera's"):
        mog.pick(table, camera=mog.Camera.default())
