"""mog.Camera (the camera file's fields), mog.render_rgbd and mog.CameraRenderer (the picking
cell's RGB-D camera, as `mog camera render`)."""

import json

import numpy as np
import pytest

import mog


@pytest.fixture(scope="module")
def table():
    return mog.Scene.generate("paper-table", seed=1, objects=6)


@pytest.fixture(scope="module")
def renderer():
    return mog.CameraRenderer(noise=False)


def test_default_camera_is_the_cli_default(cli_json):
    assert mog.Camera.default().to_dict() == cli_json("camera", "default")
    tilted = cli_json("camera", "default", "--height", 0.75, "--tilt", 0.14, "--yaw", 0.5)
    assert mog.Camera.default(height=0.75, tilt=0.14, yaw=0.5).to_dict() == tilted


def test_camera_fields_and_round_trip():
    c = mog.Camera.default(height=0.9, x=0.1)
    assert (c.width, c.height, c.depth_scale) == (640, 480, 0.001)
    assert c.K.shape == (3, 3) and c.K[0, 0] == 570.0 and c.K[2, 2] == 1.0
    assert c.table_from_camera.shape == (4, 4)
    assert c.table_from_camera[2, 3] == pytest.approx(0.9) and c.table_from_camera[0, 3] == pytest.approx(0.1)
    assert c.D == [0.0] * 5
    d = c.to_dict()
    assert "D" not in d
    d["D"] = [0.05, -0.1, 0.0, 0.0, 0.0]
    d["K"][2] = 321.5
    back = mog.Camera.from_dict(d)
    assert back.D == d["D"] and back.K[0, 2] == 321.5
    assert back.to_dict() == json.loads(json.dumps(d))
    assert back == mog.Camera.from_dict(back.to_dict())


def test_bad_cameras_name_the_field():
    d = mog.Camera.default().to_dict()
    d["K"] = d["K"][:8]
    with pytest.raises(mog.InputError, match=r"cam: K: must be 9 numbers") as e:
        mog.Camera.from_dict(d, source="cam")
    assert e.value.path == "K"
    d = mog.Camera.default().to_dict()
    d["table_from_camera"][0][0] = 2.0
    with pytest.raises(mog.InputError, match="not a rigid transform"):
        mog.Camera.from_dict(d)
    d = mog.Camera.default().to_dict()
    d["extra"] = 1
    with pytest.raises(mog.InputError, match="extra: unknown field"):
        mog.Camera.from_dict(d)
    with pytest.raises(mog.InputError, match="height"):
        mog.Camera.default(height=-1.0)


def test_render_gives_numpy_images_of_the_camera(table, renderer):
    camera = mog.Camera.default(height=0.8, tilt=0.1, yaw=0.3)
    color, depth, cam = renderer.render(table, camera, seed=0)
    assert color.shape == (480, 640, 3) and color.dtype == np.uint8
    assert depth.shape == (480, 640) and depth.dtype == np.uint16
    assert cam == camera
    # a dict of the camera file's fields does as well; anything else is refused.
    assert np.array_equal(renderer.render(table, camera.to_dict())[1], renderer.render(table, camera)[1])
    with pytest.raises(mog.InputError, match="camera: must be a mog.Camera"):
        renderer.render(table, "overhead")
    assert renderer.backend in ("egl", "osmesa")
    assert renderer.gl_renderer
    # straight down from 0.85 m, the table between x = 0.24 and 0.3 m (no object there) is 850 mm away.
    _, depth, _ = renderer.render(table)
    assert np.count_nonzero(np.abs(depth[100:380, 480:520].astype(int) - 850) <= 1) > 0.9 * 280 * 40


def test_same_seed_same_frame_other_seed_other_noise(table):
    a = mog.render_rgbd(table, seed=5)
    b = mog.render_rgbd(table, seed=5)
    c = mog.render_rgbd(table, seed=6)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[1], c[1])
    # noisy frames miss some depth (edges, the projector's shadows, holes), most is there.
    missing = np.count_nonzero(a[1] == 0) / a[1].size
    assert 0.005 < missing < 0.1


def test_options_are_checked_and_change_the_image(table):
    with pytest.raises(mog.InputError, match="lighting: must be one of overhead, window, dim, flat"):
        mog.render_rgbd(table, lighting="candle")
    with pytest.raises(mog.InputError, match="table_color"):
        mog.render_rgbd(table, table_color="plaid")
    with pytest.raises(mog.InputError, match="gl: must be auto, egl or osmesa"):
        mog.render_rgbd(table, gl="vulkan")
    with pytest.raises(mog.InputError, match="seed"):
        mog.render_rgbd(table, seed=-1)
    red, _, _ = mog.render_rgbd(table, noise=False, table_color="red")
    dim, _, _ = mog.render_rgbd(table, noise=False, lighting="dim")
    patch = (slice(100, 380), slice(480, 520))
    r, g, b = red[patch].reshape(-1, 3).mean(axis=0)
    assert r > 2 * g and r > 2 * b
    assert dim[patch].mean() < 0.6 * mog.render_rgbd(table, noise=False)[0][patch].mean()
