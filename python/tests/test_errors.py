"""Bad input raises mog.InputError, a ValueError whose text is the CLI's message."""

import json

import numpy as np
import pytest

import mog

BAD_SCENES = {
    "pose_not_a_number": '{"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, "x"]}]}',
    "unknown_shape": '{"objects": [{"id": "a", "shape": "nope", "pose": [0, 0, 0]}]}',
    "not_convex": '{"objects": [{"id": "a", "vertices": [[0,0],[0.02,0],[0.01,0.002],[0.02,0.02],[0,0.02]],'
                  ' "height": 0.02, "pose": [0, 0, 0]}]}',
    "overlap": '{"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 0]},'
               ' {"id": "b", "shape": "r_1", "pose": [0.001, 0, 0]}]}',
    "unknown_field": '{"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 0], "mass": 1}]}',
    "bad_gripper": '{"objects": [{"id": "a", "shape": "r_1", "pose": [0, 0, 0]}], "gripper": {"opening": -1}}',
    "empty": '{"objects": []}',
    "duplicate_key": '{"objects": [{"id": "a", "id": "b", "shape": "r_1", "pose": [0, 0, 0]}]}',
    "truncated": '{"objects": [{"id": "a"',
    "huge_coordinate": '{"objects": [{"id": "a", "shape": "r_1", "pose": [1000, 0, 0]}]}',
}


def cli_message(stderr):
    assert stderr.startswith("mog: error: "), stderr
    return stderr[len("mog: error: "):].rstrip("\n")


@pytest.mark.parametrize("name", sorted(BAD_SCENES))
def test_scene_errors_are_the_cli_messages(name, tmp_path, cli):
    path = tmp_path / f"{name}.json"
    path.write_text(BAD_SCENES[name])
    code, out, err = cli("scene", "validate", path)
    assert code == 2 and out == ""
    with pytest.raises(ValueError) as e:
        mog.Scene.load(str(path))
    assert str(e.value) == cli_message(err)
    assert isinstance(e.value, mog.InputError)
    assert e.value.source == str(path)
    assert str(e.value) == ": ".join(p for p in (e.value.source, e.value.path, e.value.message) if p)
    # the same text without a file: only the source differs
    if name not in ("duplicate_key", "truncated"):  # a dict has neither
        with pytest.raises(ValueError) as d:
            mog.Scene.from_dict(json.loads(BAD_SCENES[name]))
        assert str(d.value) == cli_message(err).replace(str(path), "<dict>", 1)
    with pytest.raises(ValueError) as t:
        mog.Scene.from_json(BAD_SCENES[name], source=str(path))
    assert str(t.value) == cli_message(err)


def test_missing_file_is_the_cli_message(tmp_path, cli):
    path = tmp_path / "none.json"
    _, _, err = cli("scene", "validate", path)
    with pytest.raises(ValueError) as e:
        mog.Scene.load(str(path))
    assert str(e.value) == cli_message(err)


# argument errors: the CLI's message with the flag's name as the keyword's.
@pytest.mark.parametrize("flags,call", [
    (["plan", "--group", "pentagon,nope"], lambda s: mog.plan(s, group="pentagon,nope")),
    (["plan", "--group", "thin,thin"], lambda s: mog.plan(s, group="thin,thin")),
    (["candidates", "--group", "nope"], lambda s: mog.candidates(s, group=["nope"])),
    (["check", "--grasp", "nan,0,0"], lambda s: mog.check(s, (float("nan"), 0, 0))),
    (["check", "--grasp", "1,2"], lambda s: mog.check(s, (1, 2))),
    (["check", "--grasp", "0,500,0"], lambda s: mog.check(s, (0, 500, 0))),
    (["plan", "--seed", "-1"], lambda s: mog.plan(s, seed=-1)),
])
def test_argument_errors_are_the_cli_messages(flags, call, cli, scene):
    code, _, err = cli(*flags)
    assert code == 2
    flag = flags[1]
    with pytest.raises(ValueError) as e:
        call(scene)
    assert str(e.value) == cli_message(err).replace(flag + ":", flag[2:] + ":", 1)
    assert e.value.source == flag[2:]


def test_other_argument_errors(scene):
    with pytest.raises(ValueError, match='^method: unknown method "fast"'):
        mog.plan(scene, method="fast")
    with pytest.raises(ValueError, match="^threads: must be in"):
        mog.plan(scene, threads=0)
    with pytest.raises(ValueError, match="^positions: must be in"):
        mog.candidates(scene, positions=0)
    with pytest.raises(ValueError, match='^scheme: unknown scheme "hex"'):
        mog.candidates(scene, scheme="hex")
    with pytest.raises(ValueError, match='^criterion: unknown criterion "drop"'):
        mog.simulate(scene, (0, 0, 0), criterion="drop")
    with pytest.raises(ValueError, match="^group: is empty"):
        mog.plan(scene, group=[])
    with pytest.raises(ValueError, match="^grasp: expected"):
        mog.check(scene, "0,0,0")
    with pytest.raises(ValueError, match="^grasp: expected numbers"):
        mog.check(scene, (0, "a", 0))
    with pytest.raises(ValueError, match="^seed: expected a non-negative integer"):
        mog.plan(scene, seed=1.5)
    with pytest.raises(ValueError, match="^pose: must be finite"):
        mog.SceneObject("a", "r_1", (0, float("inf"), 0))
    with pytest.raises(ValueError, match='^shape: unknown shape "nope"'):
        mog.SceneObject("a", "nope", (0, 0, 0))


def test_dict_values_json_cannot_hold():
    with pytest.raises(ValueError, match=r"^<dict>: objects\[0\].pose\[1\]: must be a finite number, got nan$"):
        mog.Scene.from_dict({"objects": [{"id": "a", "shape": "r_1", "pose": [0, float("nan"), 0]}]})
    with pytest.raises(ValueError, match=r"^<dict>: objects\[0\]: keys must be strings, got int 1$"):
        mog.Scene.from_dict({"objects": [{1: "a"}]})
    with pytest.raises(ValueError, match=r"^<dict>: objects\[0\].pose: a set cannot be written as JSON"):
        mog.Scene.from_dict({"objects": [{"id": "a", "shape": "r_1", "pose": {0}}]})
    deep = []
    for _ in range(70):
        deep = [deep]
    with pytest.raises(ValueError, match="^<dict>: nesting deeper than 64 levels at objects"):
        mog.Scene.from_dict({"objects": deep})
    with pytest.raises(ValueError, match=r"^scene.json: \(document\): must be an object"):
        mog.Scene.from_dict([1, 2], source="scene.json")
    with pytest.raises(ValueError, match=r"^<dict>: objects\[0\].id: is not valid Unicode text"):
        mog.Scene.from_dict({"objects": [{"id": "\udc80", "shape": "r_1", "pose": [0, 0, 0]}]})


def test_shape_and_gripper_errors_name_the_field():
    with pytest.raises(ValueError, match="^Shape.from_vertices: shape.vertices: .*not convex"):
        mog.Shape.from_vertices([[0, 0], [0.02, 0], [0.01, 0.002], [0.02, 0.02], [0, 0.02]], 0.02)
    with pytest.raises(ValueError, match=r"^Shape.from_vertices: shape.vertices\[1\]\[0\]: must be a number"):
        mog.Shape.from_vertices([[0, 0], ["a", 0], [0, 0.02]], 0.02)
    with pytest.raises(ValueError, match="^Shape.from_vertices: shape.height: must be a positive length"):
        mog.Shape.from_vertices(np.array([[0, 0], [0.02, 0], [0, 0.02]]), -1.0)
    with pytest.raises(ValueError, match='^Shape.from_vertices: shape.color: unknown colour "mauve"'):
        mog.Shape.from_vertices([[0, 0], [0.02, 0], [0, 0.02]], 0.02, color="mauve")
    with pytest.raises(ValueError, match="^Gripper: gripper.opening: "):
        mog.Gripper(opening=-0.01)
    with pytest.raises(ValueError, match='^Gripper: gripper.preset: unknown gripper preset "claw"'):
        mog.Gripper("claw")
    with pytest.raises(ValueError, match="^Gripper: gripper.grip: unknown field"):
        mog.Gripper(grip=1)
