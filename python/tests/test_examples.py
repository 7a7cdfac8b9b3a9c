"""examples/python runs and draws what it planned."""

import subprocess
import sys

import numpy as np
from matplotlib import image

import mog
from conftest import SCENES, SOURCE_DIR

EXAMPLE = SOURCE_DIR / "examples" / "python" / "plan_and_draw.py"


def hex_rgb(color):
    return np.array([int(color[i:i + 2], 16) for i in (1, 3, 5)]) / 255.0


def pixels_near(img, rgb, tol=0.06):
    return int(np.sum(np.all(np.abs(img[:, :, :3] - rgb) < tol, axis=2)))


def test_plan_and_draw(tmp_path):
    out = tmp_path / "grasp.png"
    scene = SCENES / "three_in_a_row.json"
    r = subprocess.run([sys.executable, str(EXAMPLE), str(scene), "--out", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "found: True" in r.stdout
    img = image.imread(str(out))
    assert img.shape[0] > 100 and img.shape[1] > 100
    # the jaws and every object's colour are on the picture
    assert pixels_near(img, hex_rgb("#1f2937")) > 50
    for obj in mog.Scene.load(str(scene)).objects:
        # drawn at alpha 0.85 over white
        blended = 0.85 * hex_rgb(obj.shape.color) + 0.15
        assert pixels_near(img, blended) > 50, obj.id


def test_bad_scene_fails_with_the_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"objects": []}')
    r = subprocess.run([sys.executable, str(EXAMPLE), str(bad), "--out", str(tmp_path / "x.png")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode != 0
    assert f"{bad}: objects: is empty" in r.stderr
    assert not (tmp_path / "x.png").exists()
