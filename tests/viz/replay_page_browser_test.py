"""The replay page in a real browser: headless Chromium loads the page written by
`mog render --simulate --html`, dumps the DOM after the page's script ran and takes a
screenshot. The page writes its status (data-status on <body>: loading, ready or error),
every script error (window error events, into #errors) and where it drew each object and
jaw (#probes, JSON in page pixels); the test checks the status, that no error was raised,
and that the screenshot has each object's fate colour and the jaws' colour at those pixels.

Chromium runs as root in containers and chroots, offline: no sandbox, no GPU, no network
services, a new empty profile each time. Each run takes about two seconds.
"""

import html
import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest
from PIL import Image

CLI = os.environ.get("MOG_CLI")
WIDTH, HEIGHT = 1200, 800
BACKGROUND = (0xF8, 0xFA, 0xFC)
GRASP = "0.003646,-0.009775,1.795196"  # succeeds on the default scene: every object picked
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-dev-shm-usage", "--disable-extensions", "--hide-scrollbars", "--mute-audio",
         "--force-device-scale-factor=1", f"--window-size={WIDTH},{HEIGHT}"]


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail("chromium is not installed (scripts/setup.sh installs it)")


def load(page, fragment="", tmp_path=None, virtual_ms=None):
    """(dom, screenshot) of `page` opened at `fragment` (e.g. '#frame=last'); with
    `virtual_ms`, after that much virtual time has passed (timers run, no waiting)."""
    shot = Path(tmp_path) / f"shot{abs(hash(fragment))}.png"
    budget = [f"--virtual-time-budget={virtual_ms}"] if virtual_ms else []
    with tempfile.TemporaryDirectory(prefix="mog-chromium-") as profile:
        r = subprocess.run([chromium(), *FLAGS, *budget, f"--user-data-dir={profile}", "--dump-dom",
                            f"--screenshot={shot}", page.resolve().as_uri() + fragment],
                           capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert shot.is_file(), r.stderr[-2000:]
    return r.stdout, Image.open(shot).convert("RGB")


def status(dom):
    m = re.search(r'<body[^>]*data-status="([a-z]+)"', dom)
    return m.group(1) if m else None


def element_text(dom, element_id):
    m = re.search(rf'id="{element_id}"[^>]*>(.*?)</', dom, re.S)
    assert m, f"#{element_id} is missing"
    return html.unescape(m.group(1))


def rgb(color):
    return tuple(int(color[i:i + 2], 16) for i in (1, 3, 5))


def near(a, b, tol=6):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def assert_drawn(dom, shot, fates):
    """The page is ready, raised no error, and drew every object in its fate's colour and
    both jaws where it says it did."""
    assert status(dom) == "ready", element_text(dom, "errors")
    assert element_text(dom, "errors") == ""
    probes = json.loads(element_text(dom, "probes"))
    # the page's layout follows the width only; the DOM is dumped at a smaller height
    assert probes["viewport"][0] == WIDTH
    assert [o["fate"] for o in probes["objects"]] == fates
    for o in probes["objects"] + probes["jaws"]:
        assert 0 <= o["x"] < WIDTH and 0 <= o["y"] < HEIGHT, o
        pixel = shot.getpixel((o["x"], o["y"]))
        assert pixel != BACKGROUND, o
        assert near(pixel, rgb(o["color"])), (o, pixel)
    # the rest of the picture is mostly table, not one flat colour and not blank
    colours = shot.getcolors(maxcolors=1 << 20)
    assert len(colours) > 50
    return probes


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    if not CLI:
        pytest.fail("MOG_CLI must name the mog executable (ctest sets it)")
    out = tmp_path_factory.mktemp("replay") / "grasp.html"
    r = subprocess.run([CLI, "render", "--grasp", GRASP, "--simulate", "--html", str(out)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["html"] == str(out)
    return out


def test_page_is_self_contained(page):
    text = page.read_text()
    for needle in ("http://", "https://", "<link", "<img", "<script src", "<iframe"):
        assert needle not in text


def test_first_frame_draws_objects_and_open_jaws(page, tmp_path):
    dom, shot = load(page, "", tmp_path)
    probes = assert_drawn(dom, shot, ["picked", "picked", "picked"])
    assert probes["frame"] == 0
    assert "outcome: success" in dom
    assert "simulated grasp (1 of 1)" in dom
    shot.save(tmp_path / "first.png")


def test_last_frame_shows_the_lifted_objects(page, tmp_path):
    dom, shot = load(page, "#frame=last", tmp_path)
    probes = assert_drawn(dom, shot, ["picked", "picked", "picked"])
    assert probes["frame"] > 5
    assert "lift" in element_text(dom, "now") or "+" in dom


def test_play_runs_through_the_frames_and_stops(page, tmp_path):
    data = re.search(r'id="replay-data">(.*?)</script>', page.read_text(), re.S).group(1)
    last = len(json.loads(data)["episodes"][0]["frames"]) - 1
    assert last > 5
    # 0.1x real time: a frame every 100 ms of page time
    dom, _ = load(page, "#play", tmp_path, virtual_ms=500)
    assert status(dom) == "ready", element_text(dom, "errors")
    playing = json.loads(element_text(dom, "probes"))["frame"]
    assert 1 <= playing < last
    assert "pause" in element_text(dom, "play")
    dom, shot = load(page, "#play", tmp_path, virtual_ms=1000 + 200 * last)
    probes = assert_drawn(dom, shot, ["picked", "picked", "picked"])
    assert probes["frame"] == last and "play" in element_text(dom, "play")  # stopped at the end


def test_several_episodes_step_by_attempt(tmp_path):
    if os.environ.get("MOG_PYTHON", "ON").upper() in ("OFF", "0", "FALSE"):
        pytest.skip("built without the Python module")
    mog = pytest.importorskip("mog")
    scene = mog.Scene.default()
    grasp = tuple(float(v) for v in GRASP.split(","))
    hit = mog.simulate(scene, grasp, frames=True)
    miss = mog.simulate(scene, (0.0, 0.0, 0.0), group=["thin", "rect"], frames=True)
    page = tmp_path / "run.html"
    page.write_text(mog.replay_html([hit, miss], title="two attempts"))
    dom, shot = load(page, "#episode=1", tmp_path)
    probes = assert_drawn(dom, shot, miss_fates(miss, scene))
    assert probes["episode"] == 1
    assert "grasp 2 (2 of 2)" in dom
    assert f"outcome: {miss.verdict}" in dom


def miss_fates(sim, scene):
    held = set(sim.held)
    fates = []
    for i in scene.ids:
        in_group = i in sim.group
        if sim.verdict == "inconclusive":
            fates.append("unknown" if in_group else "untouched")
        elif in_group:
            fates.append("picked" if i in held else "missed")
        else:
            fates.append("carried" if i in held else "untouched")
    return fates


def test_a_script_error_is_reported(page, tmp_path):
    # the same page with broken data: the error handler must catch and show it.
    broken = tmp_path / "broken.html"
    text = page.read_text()
    broken.write_text(re.sub(r'(id="replay-data">)\{', r'\1{"broken": ', text, count=1))
    dom, _ = load(broken, "", tmp_path)
    assert status(dom) == "error"
    assert "script error" in element_text(dom, "errors")
