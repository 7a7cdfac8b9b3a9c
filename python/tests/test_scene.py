"""Scenes from files, JSON text, dicts and objects; back to dicts; the library, shapes and
the gripper."""

import json

import numpy as np
import pytest

import mog
from conftest import SCENES

TWO = {
    "objects": [
        {"id": "a", "shape": "red_triangle", "pose": [0.01, -0.02, 0.3]},
        {"id": "b", "vertices": [[-0.01, -0.01], [0.01, -0.01], [0.0, 0.012]], "height": 0.03,
         "color": "blue", "pose": [0.05, 0.0, 0.0]},
    ],
    "gripper": {"preset": "robotiq-2f85", "force": 80},
}


def test_file_text_and_dict_give_the_same_scene():
    path = SCENES / "three_in_a_row.json"
    a = mog.Scene.load(str(path))
    b = mog.Scene.from_json(path.read_text())
    c = mog.Scene.from_dict(json.loads(path.read_text()))
    assert a.to_dict() == b.to_dict() == c.to_dict()
    assert len(a) == 3


def test_to_dict_is_the_cli_normalised_scene(cli_json):
    path = SCENES / "three_in_a_row.json"
    assert mog.Scene.load(str(path)).to_dict() == cli_json("scene", "validate", path)
    assert mog.Scene.default().to_dict() == mog.Scene.load(str(SCENES / "default.json")).to_dict()


def test_round_trip_keeps_inline_shapes_and_gripper():
    s = mog.Scene.from_dict(TWO)
    d = s.to_dict()
    assert mog.Scene.from_dict(d).to_dict() == d
    assert d["objects"][0] == {"id": "a", "shape": "red_triangle", "pose": [0.01, -0.02, 0.3]}
    assert d["objects"][1]["color"] == "blue" and len(d["objects"][1]["vertices"]) == 3
    assert d["gripper"]["force"] == 80.0 and d["gripper"]["opening"] == 0.075
    assert json.loads(s.to_json()) == d


def test_numpy_arrays_are_accepted_in_dicts():
    d = {"objects": [
        {"id": "a", "shape": "r_1", "pose": np.array([0.0, 0.0, 0.1])},
        {"id": "b", "vertices": np.array([[-0.01, -0.01], [0.01, -0.01], [0.0, 0.012]]),
         "height": np.float32(0.03), "pose": (np.float64(0.05), np.int64(0), 0)},
    ]}
    s = mog.Scene.from_dict(d)
    assert s["b"].pose == (0.05, 0.0, 0.0)
    assert s["b"].shape.height == pytest.approx(0.03)


def test_scene_objects_and_lookup(scene):
    assert scene.ids == ["pentagon", "thin", "rect"]
    assert scene["thin"].id == "thin" and scene[1].id == "thin" and scene[-1].id == "rect"
    o = scene["pentagon"]
    assert o.shape.name == "blue_pentagon"
    assert o.vertices.shape == (5, 2)
    assert o.shape.vertices.shape == (5, 2)
    # the world footprint is the shape moved to the pose
    x, y, t = o.pose
    v = o.shape.vertices
    rotated = v @ np.array([[np.cos(t), np.sin(t)], [-np.sin(t), np.cos(t)]]) + [x, y]
    assert np.allclose(np.sort(rotated, axis=0), np.sort(o.vertices, axis=0))
    with pytest.raises(KeyError):
        scene["nope"]
    with pytest.raises(IndexError):
        scene[3]


def test_scene_from_objects_library_and_vertex_arrays():
    tri = mog.Shape.from_vertices(np.array([[-0.01, -0.01], [0.01, -0.01], [0.0, 0.012]]), 0.03, color="#336699")
    assert tri.name == "" and tri.color == "#336699" and tri.area == pytest.approx(0.02 * 0.022 / 2)
    s = mog.Scene([mog.SceneObject("a", "red_triangle", (0.01, -0.02, 0.3)),
                   mog.SceneObject("b", tri, (0.05, 0.0, 0.0))], mog.Gripper(force=80))
    assert s.to_dict() == mog.Scene.from_dict({**TWO, "objects": [TWO["objects"][0], {
        "id": "b", "vertices": [[-0.01, -0.01], [0.01, -0.01], [0.0, 0.012]], "height": 0.03,
        "color": "#336699", "pose": [0.05, 0.0, 0.0]}]}).to_dict()
    with pytest.raises(ValueError, match='objects\\[1\\]: object "b" overlaps object "a"'):
        mog.Scene([mog.SceneObject("a", "r_1", (0, 0, 0)), mog.SceneObject("b", "r_1", (0, 0, 0))])
    with pytest.raises(ValueError, match='objects\\[1\\].id: id "a" is used by more than one object'):
        mog.Scene([mog.SceneObject("a", "r_1", (0, 0, 0)), mog.SceneObject("a", "r_1", (0.1, 0, 0))])


def test_library():
    lib = mog.library()
    assert len(lib) == 34 and len(lib.names()) == 34
    assert "red_triangle" in lib and "nope" not in lib
    s = lib["r_1"]
    assert s.object_class == "t2" and s.min_diameter == pytest.approx(0.007, abs=1e-9)
    assert s.to_dict()["name"] == "r_1"
    assert [x.name for x in lib] == lib.names()
    with pytest.raises(KeyError):
        lib["nope"]


def test_extra_library_file(tmp_path):
    f = tmp_path / "lib.json"
    f.write_text(json.dumps({"objects": [{"name": "puck", "vertices": [[0, 0], [0.03, 0], [0.03, 0.03], [0, 0.03]],
                                          "height": 0.01}]}))
    lib = mog.Library.load([str(f)])
    assert len(lib) == 35 and "puck" in lib
    d = {"objects": [{"id": "p", "shape": "puck", "pose": [0, 0, 0]}]}
    assert mog.Scene.from_dict(d, library=lib)["p"].shape.name == "puck"
    assert mog.SceneObject("p", "puck", (0, 0, 0), library=lib).shape.height == 0.01
    with pytest.raises(ValueError, match='unknown shape "puck"'):
        mog.Scene.from_dict(d)


def test_gripper_presets_and_overrides():
    g = mog.Gripper(opening=0.06, force=50)
    assert (g.preset, g.opening, g.force, g.plate_length) == ("robotiq-2f85", 0.06, 50.0, 0.02)
    assert g.to_dict()["opening"] == 0.06
    assert "robotiq-2f85" in mog.Gripper.presets()
    assert mog.Gripper() == mog.Scene.default().gripper


def test_save_writes_the_normalised_scene(tmp_path):
    s = mog.Scene.from_dict(TWO)
    path = tmp_path / "s.json"
    s.save(str(path))
    assert mog.Scene.load(str(path)).to_dict() == s.to_dict()
    with pytest.raises(ValueError, match="no/such/dir"):
        s.save(str(tmp_path / "no" / "such" / "dir" / "s.json"))


def overlapping_pair(gap):
    """Two 30 mm squares `gap` apart along x (negative: overlapping)."""
    square = [[-0.015, -0.015], [0.015, -0.015], [0.015, 0.015], [-0.015, 0.015]]
    return {"objects": [{"id": "a", "vertices": square, "height": 0.02, "pose": [0.0, 0.0, 0.0]},
                        {"id": "b", "vertices": square, "height": 0.02, "pose": [0.03 + gap, 0.0, 0.0]}]}


def test_slightly_overlapping_observation_is_separated_with_a_warning(cli_json, tmp_path):
    path = tmp_path / "overlap.json"
    path.write_text(json.dumps(overlapping_pair(-0.001)))
    with pytest.warns(UserWarning, match='moved object "[ab]" by 0.5'):
        s = mog.Scene.load(str(path))
    assert s.to_dict() == cli_json("scene", "validate", path)
    xa, xb = s["a"].pose[0], s["b"].pose[0]
    assert xb - xa >= 0.03


def test_strict_and_tolerance_refuse_what_the_cli_refuses():
    doc = overlapping_pair(-0.001)
    with pytest.raises(ValueError, match="overlap"):
        mog.Scene.from_dict(doc, strict=True)
    with pytest.raises(ValueError, match="overlap"):
        mog.Scene.from_dict(doc, overlap_tolerance=0.0005)
    with pytest.warns(UserWarning):
        mog.Scene.from_dict(doc, pose_sigma=(0.001, 0.0175))
    with pytest.raises(ValueError, match="strict"):
        mog.Scene.from_dict(doc, strict=True, overlap_tolerance=0.01)
