"""One seed, one run, whichever way the picking system is driven: run_picking (mog.pick),
mog.Picker by hand, `mog next` with a state file, mog.pick(cell=...), and the example's
robot behind a JSON server in another process give the same attempts, grasps and
outcomes."""

import json
import math
import subprocess
import sys

import pytest

import mog
from conftest import SCENES, SOURCE_DIR

SEED = 5
NOISE = (0.0015, 0.015)  # enough for some grasps to fail on what the camera saw
ROBOT = {"base_from_table": [[0, 1, 0, 0.0], [-1, 0, 0, 0.05], [0, 0, 1, 0.02], [0, 0, 0, 1]], "neutral_yaw": 0.4,
         "bin_drop": [0.45, 0.0, 0.15]}
EXAMPLE = SOURCE_DIR / "examples" / "python" / "robot_loop.py"


@pytest.fixture(scope="module")
def table():
    # 10 objects of the paper's table generator: a few groups, a few singles
    return mog.Scene.generate("paper-table", seed=1, objects=10)


def attempts(log, stop):
    """What must agree: each attempt's group, grasp, whether it picked and what; and why the
    run stopped."""
    return [(a["group"], a["grasp"], a["outcome"] == "picked", sorted(a["picked"])) for a in log] + [stop]


def assert_same_run(run, reference, tolerance=0.0):
    assert len(run) == len(reference)
    assert run[-1] == reference[-1]
    for (group, grasp, ok, picked), (group0, grasp0, ok0, picked0) in zip(run[:-1], reference[:-1]):
        assert group == group0
        assert all(abs(a - b) <= tolerance for a, b in zip(grasp, grasp0)), (grasp, grasp0)
        assert (ok, picked) == (ok0, picked0)


@pytest.fixture(scope="module")
def reference(table):
    """run_picking, in the table frame (no robot)."""
    run = mog.pick(table, seed=SEED, pose_noise=NOISE)
    assert run.attempts >= 3 and run.objects_picked >= 8
    assert 0 < run.success_rate_percent < 100  # failed grasps too: the failure memory matters
    return attempts(run.to_dict()["attempts_log"], run.stop["reason"])


@pytest.fixture(scope="module")
def robot_reference(table):
    """run_picking with the robot: the simulated cell executes robot-frame steps."""
    run = mog.pick(table, seed=SEED, pose_noise=NOISE, robot=mog.Robot.from_dict(ROBOT))
    log = run.to_dict()["attempts_log"]
    assert all("grasp_pose" in a for a in log)
    return attempts(log, run.stop["reason"])


def test_the_robot_frame_run_is_the_table_frame_run(reference, robot_reference):
    # the cell maps each grasp pose back to the table: to 1e-9, the same run
    assert_same_run(robot_reference, reference, 1e-9)


def test_the_picker_by_hand(table, robot_reference):
    robot = mog.Robot.from_dict(ROBOT)
    cell = mog.SimulatedCell(table, seed=SEED, pose_noise=NOISE, robot=robot)
    picker = mog.Picker("multi", seed=SEED, pose_noise=NOISE, robot=robot)
    while (step := picker.next(cell.observe())) is not None:
        picker.report(step, cell.execute(step))
    assert_same_run(attempts(picker.attempts_log, picker.stop["reason"]), robot_reference)


def test_mog_next_with_a_state_file(table, robot_reference, cli, tmp_path):
    robot_file = tmp_path / "robot.json"
    robot_file.write_text(json.dumps(ROBOT))
    state = tmp_path / "state.json"
    observation = tmp_path / "observation.json"
    cell = mog.SimulatedCell(table, seed=SEED, pose_noise=NOISE, robot=mog.Robot.from_dict(ROBOT))
    flags = ["--seed", SEED, "--pose-noise", f"{NOISE[0]},{NOISE[1]}", "--robot", robot_file]
    report = []
    log = []
    for _ in range(50):
        observation.write_text(cell.observe().to_json())
        code, out, err = cli("next", "--scene", observation, "--state", state, *flags, *report)
        assert code == 0, err
        answer = json.loads(out)
        step = answer["step"]
        if step is None:
            break
        e = cell.execute(step)  # the step's JSON, as a robot node gets it
        log.append({**step, "outcome": e["outcome"], "picked": e["picked"]})
        report = ["--report", "picked:" + ",".join(e["picked"]) if e["picked"] else "failed"]
        flags = []  # the state holds the options now
    assert json.loads(state.read_text())["stopped"]
    assert_same_run(attempts(log, answer["stop"]["reason"]), robot_reference)


def test_mog_pick_on_a_cell(table, robot_reference):
    robot = mog.Robot.from_dict(ROBOT)
    cell = mog.SimulatedCell(table, seed=SEED, pose_noise=NOISE, robot=robot)
    run = mog.pick(cell=cell, robot=robot, seed=SEED, pose_noise=NOISE)
    assert_same_run(attempts(run.to_dict()["attempts_log"], run.stop["reason"]), robot_reference)
    assert sorted(run.objects_left) == sorted(o.id for o in cell.table.objects)


def test_the_example_drives_a_robot_in_another_process(tmp_path, table):
    scene = tmp_path / "table.json"
    scene.write_text(table.to_json())
    r = subprocess.run([sys.executable, str(EXAMPLE), str(scene), "--seed", str(SEED), "--pose-noise",
                        f"{NOISE[0]},{NOISE[1]}", "--json", "--idle", "30"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    run = json.loads(r.stdout)
    # the same run as mog.pick with the example's robot, in this process
    example_robot = mog.Robot(**{"base_from_table": [[1, 0, 0, 0.0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]],
                                 "bin_drop": (0.45, 0.0, 0.15)})
    local = mog.pick(mog.Scene.load(str(scene)), seed=SEED, pose_noise=NOISE, robot=example_robot)
    assert_same_run(attempts(run["attempts_log"], run["stop"]["reason"]),
                    attempts(local.to_dict()["attempts_log"], local.stop["reason"]))
    assert run["objects_picked"] == local.objects_picked >= 8
    for a in run["attempts_log"]:
        x, y, theta = example_robot.table_grasp(a["grasp_pose"])
        assert abs(x - a["grasp"][0]) < 1e-9 and abs(y - a["grasp"][1]) < 1e-9
        assert abs(math.remainder(theta - a["grasp"][2], math.pi)) < 1e-9
