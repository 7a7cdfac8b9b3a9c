"""mog.check: the two necessary conditions at a grasp, as `mog check`."""

import pytest

import mog
from conftest import assert_fields_match, without_timing

GRASP = (0.003646, -0.009775, 1.795196)  # admissible on the default scene


def test_check_is_the_cli_check(scene, cli_json):
    c = mog.check(scene, GRASP)
    expected = cli_json("check", "--grasp", ",".join(map(str, GRASP)))
    assert c.to_dict() == expected
    assert_fields_match(c, expected)
    assert c.admissible and c.reason == "admissible" and c.simulation is None
    assert c.h0 >= c.h_fmin and set(c.areas) == {"pentagon", "thin", "rect"}


def test_group_and_rejections(scene, cli_json):
    # a jaw lands on the pentagon, outside the group: still a collision
    c = mog.check(scene, (0.0, 0.0, 1.5707963267948966), group=["thin"])
    expected = cli_json("check", "--grasp", "0,0,1.5707963267948966", "--group", "thin")
    assert c.to_dict() == expected and c.group == ["thin"]
    assert c.reason == "collision" and c.collision and c.colliding == ["pentagon"]
    off = mog.check(scene, (0.0, -0.021, 0.0), group="thin")
    assert off.reason == "area" and not off.area_ok and off.areas["thin"] == 0.0
    far = mog.check(scene, (1.0, 1.0, 0.0))
    assert far.reason == "area" and not far.admissible and far.total_area == 0.0


def test_check_with_simulation(scene, cli_json):
    c = mog.check(scene, GRASP, simulate=True)
    expected = cli_json("check", "--grasp", ",".join(map(str, GRASP)), "--simulate")
    assert without_timing(c.to_dict()) == without_timing(expected)
    assert c.simulation.verdict == "success" and c.simulation.held == ["pentagon", "thin", "rect"]
    assert_fields_match(c.simulation, c.to_dict()["simulation"])


def test_numpy_grasp_is_accepted(scene):
    np = pytest.importorskip("numpy")
    assert mog.check(scene, np.array(GRASP)).to_dict() == mog.check(scene, GRASP).to_dict()
