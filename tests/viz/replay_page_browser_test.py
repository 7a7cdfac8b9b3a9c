"""The replay page in a real browser: headless Chromium loads the pages written by
`mog render --simulate --html` (one grasp) and `mog pick --html` (a picking run), dumps the
DOM after the page's script ran and takes a screenshot. The page writes its status (data-status on <body>: loading, ready or error),
every script error (window error events, into #errors) and where it drew each object and
jaw (#probes, JSON in page pixels); the test checks the status, that no error was raised,
and that the screenshot has each object's fate colour and the jaws' colour at those pixels.

For the picking run the test also maps the objects' poses, the cell's table and the bin
from the page's data to pixels itself (with the view transform the page reports) and
checks the screenshot there, and that stepping to a later attempt shows the table without
the objects picked before.

Chromium runs as root in containers and chroots, offline: no sandbox, no GPU, no network
services, a new empty profile each time. Each run takes about two seconds.
"""

import html
import json
import math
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
        if not o.get("visible", True):  # outside a close-up
            continue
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


# a picking run: a small paper table cleared in a few attempts.
TABLE_COLOR, BIN_COLOR = (0xEE, 0xE8, 0xDC), (0xD6, 0xD3, 0xD1)


def replay_data(page):
    text = page.read_text()
    return json.loads(re.search(r'id="replay-data">(.*?)</script>', text, re.S).group(1))


@pytest.fixture(scope="module")
def run_page(tmp_path_factory):
    if not CLI:
        pytest.fail("MOG_CLI must name the mog executable (ctest sets it)")
    d = tmp_path_factory.mktemp("run")
    table, page = d / "table.json", d / "run.html"
    r = subprocess.run([CLI, "scene", "generate", "--preset", "paper-table", "--objects", "6", "--seed", "1",
                        "--out", str(table)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([CLI, "pick", "--scene", str(table), "--max-attempts", "4", "--html", str(page), "--quiet"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout)
    assert result["html"] == str(page)
    data = replay_data(page)
    assert data["version"] == 2 and "cell" in data
    assert len(data["episodes"]) == result["attempts"] >= 2
    # a reasonable size: compact frames, the carry thinned (docs/replay.md)
    assert page.stat().st_size < 80_000 * result["attempts"]
    return page, data


def frames_of(ep):
    """The episode's frames with a pose and a height per object, as the page expands them."""
    full = []
    for fr in ep["frames"]:
        poses, heights = list(ep["poses"]), list(ep["heights"])
        for k, i in enumerate(ep["moving"]):
            poses[i], heights[i] = fr["poses"][k], fr["heights"][k]
        full.append({**fr, "poses": poses, "heights": heights})
    return full


def test_a_version_1_document_still_plays(page, tmp_path):
    # the format before the picking page: every object in every frame, no cell, no carry.
    data = replay_data(page)
    old = {k: v for k, v in data.items() if k not in ("speed", "cell")}
    old["version"] = 1
    old["episodes"] = [{**{k: v for k, v in ep.items() if k not in ("poses", "heights", "moving", "observed")},
                        "frames": [{k: v for k, v in fr.items() if k != "gripper_offset"} for fr in frames_of(ep)]}
                       for ep in data["episodes"]]
    text = json.dumps(old).replace("<", "\\u003c")
    v1 = tmp_path / "v1.html"
    v1.write_text(re.sub(r'(id="replay-data">).*?(</script>)', lambda m: m.group(1) + text + m.group(2),
                         page.read_text(), count=1, flags=re.S))
    dom, shot = load(v1, "#frame=last", tmp_path)
    probes = assert_drawn(dom, shot, ["picked", "picked", "picked"])
    assert probes["frame"] > 5 and "cell" not in probes


def centre(data, o, pose):
    c, s = math.cos(pose[2]), math.sin(pose[2])
    v = [(pose[0] + c * x - s * y, pose[1] + s * x + c * y) for x, y in data["objects"][o]["vertices"]]
    return sum(p[0] for p in v) / len(v), sum(p[1] for p in v) / len(v), v


def to_page(probes, p):
    view = probes["view"]
    return round(view["x0"] + view["scale"] * p[0]), round(view["y0"] - view["scale"] * p[1])


def inside(ring, p):
    signs = set()
    for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]):
        c = (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax)
        if c:
            signs.add(c > 0)
    return len(signs) <= 1


def patch(shot, xy, colour, r=2):
    """The share of the (2r+1)^2 pixels around xy that have `colour`."""
    hits = [near(shot.getpixel((xy[0] + dx, xy[1] + dy)), colour) for dx in range(-r, r + 1) for dy in range(-r, r + 1)]
    return sum(hits) / len(hits)


def corner_point(rect, inset=0.0125):
    (cx, cy), (sx, sy) = rect["center"], rect["size"]
    return cx - sx / 2 + inset, cy - sy / 2 + inset


def test_a_picking_run_draws_the_cell_and_each_object_where_it_lies(run_page, tmp_path):
    page, data = run_page
    ep = data["episodes"][0]
    dom, shot = load(page, "", tmp_path)
    probes = assert_drawn(dom, shot, ep["fates"])
    shot.save(tmp_path / "run_first.png")
    assert probes["episode"] == 0 and probes["view"]["mode"] == "cell" and not probes["labels"]
    assert rgb(probes["cell"]["table"]) == TABLE_COLOR and rgb(probes["cell"]["bin"]) == BIN_COLOR
    # every object at its pose in the data, filled with its fate's colour
    fate_colour = {f["name"]: f["color"] for f in data["fates"]}
    for i, o in enumerate(ep["objects"]):
        x, y, _ = centre(data, o, ep["poses"][i])
        xy = to_page(probes, (x, y))
        assert near(shot.getpixel(xy), rgb(fate_colour[ep["fates"][i]])), (data["objects"][o]["id"], xy)
    # the table and the bin beside it
    assert patch(shot, to_page(probes, corner_point(data["cell"]["table"])), TABLE_COLOR) == 1.0
    assert patch(shot, to_page(probes, corner_point(data["cell"]["bin"])), BIN_COLOR) == 1.0
    assert "attempt 1 (1 of " in dom and f"outcome: {ep['outcome']}" in dom
    assert "<td>picked so far</td>" in dom and "<td>PPH</td>" in dom


def test_the_carry_ends_over_the_bin(run_page, tmp_path):
    page, data = run_page
    ep = data["episodes"][0]
    assert ep["outcome"] == "picked"
    dom, shot = load(page, f"#frame={len(ep['frames']) - 1}", tmp_path)
    probes = assert_drawn(dom, shot, ep["fates"])
    shot.save(tmp_path / "run_carried.png")
    (cx, cy), (sx, sy) = data["cell"]["bin"]["center"], data["cell"]["bin"]["size"]
    x0, y1 = to_page(probes, (cx - sx / 2, cy - sy / 2))
    x1, y0 = to_page(probes, (cx + sx / 2, cy + sy / 2))
    over_bin = [p for p in probes["jaws"] + [o for o in probes["objects"] if o["fate"] == "picked"]]
    assert len(over_bin) > 2
    for p in over_bin:
        assert x0 < p["x"] < x1 and y0 < p["y"] < y1, p
    assert re.search(r"<td>phase</td><td class=\"v\">(carry|settle)</td>", dom)


def test_stepping_to_a_later_attempt_shows_the_table_without_the_picked_objects(run_page, tmp_path):
    page, data = run_page
    last = len(data["episodes"]) - 1
    ids = [o["id"] for o in data["objects"]]
    picked_before = {ids[e["objects"][i]] for e in data["episodes"][:last] for i, f in enumerate(e["fates"]) if f == "picked"}
    assert picked_before
    # "attempt >>" pressed `last` times from the first frame
    dom, shot = load(page, f"#next={last}", tmp_path)
    ep = data["episodes"][last]
    probes = assert_drawn(dom, shot, ep["fates"])
    shot.save(tmp_path / "run_later.png")
    assert probes["episode"] == last and f"attempt {last + 1} ({last + 1} of" in dom
    shown = {o["id"] for o in probes["objects"]}
    assert shown == {ids[o] for o in ep["objects"]} and not shown & picked_before
    # where the picked objects lay at the start, the table shows (away from this grasp)
    first = data["episodes"][0]
    rings = [centre(data, o, ep["poses"][i])[2] for i, o in enumerate(ep["objects"])]
    checked = 0
    for i, o in enumerate(first["objects"]):
        if ids[o] not in picked_before:
            continue
        x, y, _ = centre(data, o, first["poses"][i])
        if any(inside(r, (x, y)) for r in rings) or math.hypot(x - ep["grasp"][0], y - ep["grasp"][1]) < 0.05:
            continue
        assert patch(shot, to_page(probes, (x, y)), TABLE_COLOR) >= 0.8, ids[o]
        checked += 1
    assert checked > 0


def test_the_close_up_labels_the_grasped_objects(run_page, tmp_path):
    page, data = run_page
    dom, shot = load(page, "#view=grasp", tmp_path)
    probes = assert_drawn(dom, shot, data["episodes"][0]["fates"])
    shot.save(tmp_path / "run_close_up.png")
    assert probes["view"]["mode"] == "grasp" and probes["labels"]
    assert probes["view"]["scale"] > 2500
    group = [o for o in probes["objects"] if o["group"]]
    assert group and all(o["visible"] for o in group)


def test_the_side_view_shows_the_descent_before_closing_and_the_lift_after(run_page, tmp_path):
    page, data = run_page
    ep = data["episodes"][0]
    assert ep["approach"] == 0.1 and ep["retreat"] == 0.1 and ep["plate_bottom"] > 0
    phases = [fr["phase"] for fr in ep["frames"]]
    first_close = phases.index("close")
    last_lift = len(phases) - 1 - phases[::-1].index("lift")
    assert set(phases[:first_close]) == {"approach"}
    heights = {}
    for name, k in (("pre-grasp", 0), ("closing", first_close), ("lifted", last_lift)):
        dom, shot = load(page, f"#frame={k}", tmp_path)
        side = json.loads(element_text(dom, "probes"))["side"]
        assert side is not None, name
        for jaw in side["jaws"]:  # the jaws are drawn where the page says, in their colour
            assert patch(shot, (jaw["x"], jaw["y"]), rgb(side["color"]), r=1) == 1.0, (name, jaw)
        assert patch(shot, (side["table"]["x"], side["table"]["y"]), TABLE_COLOR, r=1) == 1.0
        heights[name] = side["jaws"][0]["y"]
        assert abs(side["lift"] - ep["frames"][k]["lift"]) < 1e-9
    # page y grows downwards: the jaws come down onto the grasp, then rise with the load
    assert heights["pre-grasp"] < heights["closing"] > heights["lifted"]
    assert abs(heights["pre-grasp"] - heights["lifted"]) < 6  # both 0.1 m above the grasp
