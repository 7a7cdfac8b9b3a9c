"""mog.Robot, mog.Step, mog.Picker, mog.SimulatedCell and mog.pick(cell=...): the picking
system one step at a time, in the robot's frame, on your own cell."""

import json
import math

import pytest

import mog
from conftest import SCENES

# a base 0.55 m behind the table's -y edge, turned by 0.3 rad about z.
C, S = math.cos(0.3), math.sin(0.3)
X_TB = [[C, -S, 0, 0.05], [S, C, 0, -0.55], [0, 0, 1, -0.02], [0, 0, 0, 1]]


def inverse(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


BASE_FROM_TABLE = inverse(X_TB)


@pytest.fixture(scope="module")
def robot():
    return mog.Robot(BASE_FROM_TABLE)


@pytest.fixture(scope="module")
def row():
    return mog.Scene.load(str(SCENES / "three_in_a_row.json"))


def test_a_robot_has_defaults_and_round_trips(robot):
    assert robot.tcp_offset == 0.174
    assert robot.approach_distance == 0.1 and robot.lift_height == 0.1
    assert robot.bin_drop == (0.45, 0.0, 0.15)
    assert robot.base_frame == "base_link" and robot.tool_frame == "tool0"
    again = mog.Robot.from_dict(json.loads(json.dumps(robot.to_dict())))
    assert again.to_dict() == robot.to_dict()
    assert mog.Robot(BASE_FROM_TABLE, neutral_yaw=1.0, bin_drop=(0.4, 0.05, 0.2)).bin_drop == (0.4, 0.05, 0.2)


@pytest.mark.parametrize("change, path, text", [
    (lambda t: t[0].__setitem__(0, 2.0), "base_from_table", "rigid"),
    (lambda t: t[1].__setitem__(3, float("nan")), "base_from_table[1][3]", "nan"),
])
def test_hostile_transforms_name_the_field(change, path, text):
    t = [list(r) for r in BASE_FROM_TABLE]
    change(t)
    with pytest.raises(mog.InputError) as e:
        mog.Robot(t)
    assert e.value.source == "robot" and e.value.path == path
    assert text in str(e.value).lower()


def test_a_bin_beyond_reach_and_bad_fields_are_refused():
    with pytest.raises(mog.InputError, match="bin_drop: lies .* beyond its reach"):
        mog.Robot(BASE_FROM_TABLE, bin_drop=(0.45, 2.0, 0.15))
    with pytest.raises(mog.InputError, match="bin_drop"):
        mog.Robot(BASE_FROM_TABLE, bin_drop=(0.45, 0.0))
    with pytest.raises(mog.InputError, match="approach_distance"):
        mog.Robot(BASE_FROM_TABLE, approach_distance=0.0)
    with pytest.raises(mog.InputError, match="unknown field"):
        mog.Robot.from_dict({"base_from_table": BASE_FROM_TABLE, "approach": 0.1})


def test_a_step_in_the_robots_frame_maps_back_to_its_table_grasp(robot, row):
    step = mog.Picker(robot=robot).next(row)
    assert step.attempt == 1 and step.group == ["a", "b", "c"]
    assert step.grasp_pose["header"]["frame_id"] == "base_link"
    assert step.pre_grasp_approach["direction"]["header"]["frame_id"] == "tool0"
    assert step.pre_grasp_approach["desired_distance"] == 0.1
    assert step.allowed_touch_objects == step.group
    assert step.pre_grasp_posture["width"] == row.gripper.opening
    x, y, theta = robot.table_grasp(step)
    assert abs(x - step.grasp[0]) < 1e-9 and abs(y - step.grasp[1]) < 1e-9
    assert abs(math.remainder(theta - step.grasp[2], math.pi)) < 1e-9
    assert robot.table_grasp(step.grasp_pose) == (x, y, theta)
    back = mog.Step.from_dict(json.loads(json.dumps(step.to_dict())))
    assert back.to_dict() == step.to_dict()
    plain = mog.Picker().next(row)
    assert plain.grasp_pose is None and plain.grasp == step.grasp


def test_the_picker_by_hand_is_mog_pick(row):
    cell = mog.SimulatedCell(row, seed=2, pose_noise=(0.0005, 0.005))
    picker = mog.Picker("multi", seed=2, pose_noise=(0.0005, 0.005))
    while (step := picker.next(cell.observe())) is not None:
        assert picker.pending.attempt == step.attempt
        picker.report(step, cell.execute(step))
    assert picker.pending is None and picker.stop["reason"] == "table_clear"
    run = mog.pick(row, seed=2, pose_noise=(0.0005, 0.005))
    by_hand = picker.result()
    assert [a.grasp for a in by_hand.attempts_log] == [a.grasp for a in run.attempts_log]
    assert by_hand.picked == run.picked
    assert picker.metrics["objects_picked"] == run.objects_picked == 3


def test_outcomes_in_every_form(row):
    picker = mog.Picker()
    step = picker.next(row)
    picker.report(step, False)
    step = picker.next(row)  # the failed group is not planned again on this table
    assert step.group != ["a", "b", "c"]
    picker.report(step, [step.group[0]])
    step = picker.next(row)
    picker.report(step, {"outcome": "missed"})
    step = picker.next(row)
    picker.report(step, None)  # nothing known: the next observation tells
    assert picker.pending is not None
    log = picker.attempts_log
    assert [a["outcome"] for a in log] == ["missed", "picked", "missed"]
    assert log[1]["picked"] == [log[1]["group"][0]]
    with pytest.raises(mog.InputError, match="report: attempt: the step reported is attempt 1"):
        picker.report(mog.Step.from_dict(dict(log[0], objects_seen=3)), True)
    with pytest.raises(mog.InputError, match="outcome"):
        picker.report(picker.pending, 3)
    with pytest.raises(mog.InputError, match="not on the table"):
        picker.report(picker.pending, ["ghost"])


def test_the_state_round_trips_and_the_run_goes_on(row):
    a = mog.Picker("single", seed=7)
    step = a.next(row)
    a.report(step, False)
    b = mog.Picker.from_state(json.loads(json.dumps(a.state())))
    c = mog.Picker.from_state(a.to_json())
    assert b.state() == a.state() == c.state()
    sa, sb = a.next(row), b.next(row)
    assert sa.to_dict()["group"] == sb.to_dict()["group"] and sa.grasp == sb.grasp
    with pytest.raises(mog.InputError, match="state: format"):
        mog.Picker.from_state({**a.state(), "format": "x"})


class ToyRobot:
    """A pretend robot: what it grasps vanishes; it says so with the ids, or only True."""

    def __init__(self, scene, ids=True):
        self.objects = scene.to_dict()["objects"]
        self.ids = ids
        self.steps = []

    def observe(self):
        return {"objects": self.objects}

    def execute(self, step):
        self.steps.append(step)
        self.objects = [o for o in self.objects if o["id"] not in step.group]
        return list(step.group) if self.ids else True


@pytest.mark.parametrize("ids", [True, False])
def test_mog_pick_runs_the_loop_and_metrics_on_your_own_cell(row, ids):
    toy = ToyRobot(row, ids)
    run = mog.pick(cell=toy, robot=mog.Robot(BASE_FROM_TABLE))
    assert run.stop["reason"] == "table_clear"
    assert sorted(run.picked) == ["a", "b", "c"]
    assert run.attempts == len(toy.steps) == 1
    assert run.success_rate_percent == 100.0 and run.pph > 0
    assert toy.steps[0].grasp_pose is not None


def test_a_cell_is_checked(row):
    with pytest.raises(mog.InputError, match="cell: must have observe"):
        mog.pick(cell=object())
    with pytest.raises(mog.InputError, match="scene: cannot be combined with cell"):
        mog.pick(row, cell=ToyRobot(row))
    with pytest.raises(mog.InputError, match="plant_"):
        mog.pick(cell=ToyRobot(row), plant_jaw_friction=0.5)

    class Broken(ToyRobot):
        def observe(self):
            return {"objects": [{"id": "a", "shape": "nope", "pose": [0, 0, 0]}]}

    with pytest.raises(mog.InputError, match="observe\\(\\): objects\\[0\\]"):
        mog.pick(cell=Broken(row))

    class Raising(ToyRobot):
        def execute(self, step):
            raise RuntimeError("the arm stopped")

    with pytest.raises(RuntimeError, match="the arm stopped"):
        mog.pick(cell=Raising(row))


def test_the_simulated_cell_executes_robot_frame_steps(robot, row):
    cell = mog.SimulatedCell(row, robot=robot)
    step = mog.Picker(robot=robot).next(cell.observe())
    e = cell.execute(json.loads(json.dumps(step.to_dict())))  # as JSON, as a robot gets it
    assert e["outcome"] == "picked" and sorted(e["picked"]) == ["a", "b", "c"]
    assert len(cell.table) == 0
    with pytest.raises(mog.InputError, match="step: grasp_pose"):
        mog.SimulatedCell(row, robot=robot).execute(mog.Picker().next(row))
    with pytest.raises(mog.InputError, match="bin_drop: the drop point"):
        mog.SimulatedCell(row, robot=mog.Robot(BASE_FROM_TABLE, bin_drop=(0.1, 0.0, 0.15)))
