"""The GIL is released while mog plans, simulates and picks: other Python threads keep running,
and several plans run at once with the answers of one at a time."""

import re
import threading
import time

import mog
from conftest import without_timing

GRASP = (0.003646, -0.009775, 1.795196)
# seven thin plates: a plan that simulates many candidates, long enough to watch.
SEVEN = str(__import__("conftest").SCENES / "seven_thin.json")


def python_runs_during(call):
    """Runs call() in a thread while this thread counts how often it got to run Python
    code in the middle half of the call. With the GIL held by the call, it cannot."""
    span = {}
    done = threading.Event()

    def worker():
        span["start"] = time.perf_counter()
        call()
        span["end"] = time.perf_counter()
        done.set()

    ticks = []
    t = threading.Thread(target=worker)
    t.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
    t.join()
    start, end = span["start"], span["end"]
    quarter = (end - start) / 4
    inside = [x for x in ticks if start + quarter < x < end - quarter]
    return len(inside), end - start


def test_the_probe_sees_a_held_gil():
    # the regular expression engine keeps the GIL for the whole match: nothing else runs.
    inside, seconds = python_runs_during(lambda: re.match(r"(a+)+$", "a" * 21 + "b"))
    assert seconds > 0.02
    assert inside == 0


def test_plan_releases_the_gil():
    scene = mog.Scene.load(SEVEN)
    inside, seconds = python_runs_during(lambda: mog.plan(scene, method="rand-phys", seed=1))
    assert seconds > 0.02, "the plan was too short to observe"
    assert inside > 0, f"no Python ran during {seconds:.3f} s of planning"


def test_simulate_releases_the_gil(scene):
    inside, seconds = python_runs_during(lambda: mog.simulate(scene, GRASP, frames=True))
    assert inside > 0, f"no Python ran during {seconds:.3f} s of simulation"


def test_pick_releases_the_gil():
    table = mog.Scene.generate("paper-table", seed=1, objects=6)
    inside, seconds = python_runs_during(lambda: mog.pick(table, max_attempts=2))
    assert seconds > 0.02, "the run was too short to observe"
    assert inside > 0, f"no Python ran during {seconds:.3f} s of picking"


def test_candidates_release_the_gil():
    scene = mog.Scene.load(SEVEN)
    inside, seconds = python_runs_during(lambda: mog.candidates(scene, positions=3000, orientations=36))
    assert inside > 0, f"no Python ran during {seconds:.3f} s of candidate generation"


def test_parallel_plans_give_the_sequential_answers():
    scenes = [mog.Scene.load(SEVEN), mog.Scene.default()]
    sequential = [without_timing(mog.plan(s, method="rand-phys", seed=2).to_dict()) for s in scenes]
    results = [None, None]

    def run(i):
        results[i] = without_timing(mog.plan(scenes[i], method="rand-phys", seed=2).to_dict())

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == sequential
