"""mog.perceive: an RGB-D frame as numpy arrays in, the observed scene out; the same as the
CLI's `mog perceive` on the same files."""

import json

import numpy as np
import pytest

import mog


def camera(width=320, height=240, height_m=0.5):
    """A small overhead camera: 320 x 240 pixels, f = 400 px (1.2 mm per pixel on the
    table), looking straight down."""
    return {
        "width": width,
        "height": height,
        "K": [400.0, 0.0, (width - 1) / 2, 0.0, 400.0, (height - 1) / 2, 0.0, 0.0, 1.0],
        "depth_scale": 0.001,
        "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, height_m], [0, 0, 0, 1]],
    }


def table_frame(cam, box=None, box_height=0.03):
    """A flat grey table seen by `cam`; `box` (x0, x1, y0, y1) in table metres: a yellow
    block of the small_yellow_cube's colour (its walls are not drawn)."""
    h, w = cam["height"], cam["width"]
    fx, cx, cy = cam["K"][0], cam["K"][2], cam["K"][5]
    z_table = cam["table_from_camera"][2][3]
    color = np.full((h, w, 3), 190, dtype=np.uint8)
    depth = np.full((h, w), z_table, dtype=np.float32)
    if box is not None:
        z_top = z_table - box_height
        for v in range(h):
            for u in range(w):
                x = (u - cx) / fx * z_top
                y = -(v - cy) / fx * z_top
                if box[0] <= x <= box[1] and box[2] <= y <= box[3]:
                    depth[v, u] = z_top
                    color[v, u] = (0xf2, 0xd1, 0x3a)
    return color, depth


def test_an_empty_table_gives_an_empty_scene():
    cam = camera()
    color, depth = table_frame(cam)
    scene = mog.perceive(color, depth, cam)
    assert len(scene) == 0


def test_a_cube_is_found_and_uint16_units_give_the_same_scene():
    cam = camera()
    color, depth = table_frame(cam, box=(-0.0125, 0.0125, -0.0125, 0.0125))
    a = mog.perceive(color, depth, cam)
    assert [o.shape.name for o in a.objects] == ["small_yellow_cube"]
    x, y, _ = a.objects[0].pose
    assert abs(x) < 0.0015 and abs(y) < 0.0015
    d = a.to_dict()["objects"][0]
    assert 0.0 < d["pose_sigma"][0] < 0.005 and 0.0 < d["confidence"] <= 1.0
    b = mog.perceive(color, np.round(depth * 1000).astype(np.uint16), cam)
    assert a.to_dict() == b.to_dict()


def test_hostile_frames_are_input_errors():
    cam = camera()
    color, depth = table_frame(cam)
    with pytest.raises(ValueError, match="color"):
        mog.perceive(color[:, :10], depth, cam)
    with pytest.raises(ValueError, match="depth"):
        mog.perceive(color, depth.astype(np.float64), cam)
    with pytest.raises(ValueError, match="depth"):
        mog.perceive(color, np.zeros_like(depth), cam)
    bad = dict(cam, K=[1.0, 2.0])
    with pytest.raises(ValueError, match="K"):
        mog.perceive(color, depth, bad)


def test_the_cli_perceives_a_rendered_frame(tmp_path, cli):
    scene_path = tmp_path / "table.json"
    scene_path.write_text(json.dumps({"objects": [{"id": "q", "shape": "small_yellow_cube", "pose": [0.05, 0.02, 0.2]}]}))
    code, out, err = cli("camera", "render", "--scene", scene_path, "--out", tmp_path / "frame", "--seed", 3)
    if code != 0 and "OpenGL" in err:
        pytest.skip("no OpenGL context for the camera: " + err.strip())
    assert code == 0, err
    frame = tmp_path / "frame"
    code, out, err = cli("perceive", "--color", frame / "color.png", "--depth", frame / "depth.png", "--camera",
                         frame / "camera.json", "--expect", scene_path, "--overlay", tmp_path / "overlay.svg")
    assert code == 0, err
    doc = json.loads(out)
    assert [(o["id"], o["shape"]) for o in doc["objects"]] == [("q", "small_yellow_cube")]
    assert abs(doc["objects"][0]["pose"][0] - 0.05) < 0.002
    assert doc["perception"]["missing"] == [] and doc["perception"]["unexpected"] == []
    assert (tmp_path / "overlay.svg").read_text().startswith("<?xml")
    # the printed document is a scene every command reads
    printed = tmp_path / "seen.json"
    printed.write_text(out)
    assert len(mog.Scene.load(str(printed))) == 1
    # a missing file is exit 2 naming it
    code, out, err = cli("perceive", "--color", tmp_path / "nope.png", "--depth", frame / "depth.png", "--camera",
                         frame / "camera.json")
    assert code == 2 and "nope.png" in err


def test_the_report_is_the_clis_perception_block():
    cam = camera()
    color, depth = table_frame(cam, box=(-0.0125, 0.0125, -0.0125, 0.0125))
    scene, report = mog.perceive(color, depth, cam, report=True)
    assert [o.shape.name for o in scene.objects] == ["small_yellow_cube"]
    assert scene.to_dict() == mog.perceive(color, depth, cam).to_dict()
    assert isinstance(report, dict)
    for key in ("plane", "objects", "missing", "unexpected", "unexplained", "time_s"):
        assert key in report, key
    assert report["missing"] == [] and report["unexpected"] == []
    # an expected object that is not there is reported missing
    expect = mog.Scene.from_dict({"objects": [
        {"id": "c", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
        {"id": "gone", "shape": "r_1", "pose": [0.05, 0.05, 0]}]})
    seen, report = mog.perceive(color, depth, cam, expect=expect, report=True)
    assert [o.id for o in seen.objects] == ["c"]
    assert report["missing"] == ["gone"]
