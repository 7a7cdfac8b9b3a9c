"""The GIL is released while mog plans, simulates and picks: other Python threads keep running,
and several plans run at once with the answers of one at a time."""

import contextlib
import re
import sys
import threading
import time

import mog
from conftest import without_timing

GRASP = (0.003646, -0.009775, 1.795196)
# seven thin plates: a plan that simulates many candidates, long enough to watch.
SEVEN = str(__import__("conftest").SCENES / "seven_thin.json")


@contextlib.contextmanager
def no_preemption():
    """Python threads switch only where one gives the GIL up (a blocking call, or C++
    code that releases it), never on the interpreter's timer."""
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e6)
    try:
        yield
    finally:
        sys.setswitchinterval(interval)


def python_ran_inside(call):
    """Whether this thread ran Python code while another thread was inside call().

    The worker signals that it is about to call and then calls; without preemption it
    keeps the GIL from the signal into the call, so this thread, woken by the signal,
    runs only if the call gives the GIL up, and then sees the call unfinished. No clock
    is read: the answer does not depend on the machine's speed or load. (A call that
    released the GIL and then returned before this thread was scheduled at all would be
    missed; python_runs_during tries again.)"""
    about_to_call = threading.Event()
    state = {"finished": False}

    def worker():
        about_to_call.set()
        call()
        state["finished"] = True

    with no_preemption():
        t = threading.Thread(target=worker)
        t.start()
        about_to_call.wait()
        ran_inside = not state["finished"]
        t.join()
    assert state["finished"]
    return ran_inside


def python_runs_during(call, attempts=3):
    """Whether this thread ran Python code inside call() in any of a few attempts: a
    call that holds the GIL never lets it, whatever the number of attempts."""
    return any(python_ran_inside(call) for _ in range(attempts))


def test_the_probe_sees_a_held_gil():
    # the regular expression engine keeps the GIL for the whole match: nothing else runs.
    assert not python_runs_during(lambda: re.match(r"(a+)+$", "a" * 21 + "b"))


def test_the_probe_sees_a_released_gil():
    # time.sleep gives the GIL up.
    assert python_runs_during(lambda: time.sleep(0.05))


def test_plan_releases_the_gil():
    scene = mog.Scene.load(SEVEN)
    assert python_runs_during(lambda: mog.plan(scene, method="rand-phys", seed=1)), "no Python ran during planning"


def test_simulate_releases_the_gil(scene):
    assert python_runs_during(lambda: mog.simulate(scene, GRASP, frames=True)), "no Python ran during the simulation"


def test_pick_releases_the_gil():
    table = mog.Scene.generate("paper-table", seed=1, objects=6)
    assert python_runs_during(lambda: mog.pick(table, max_attempts=2)), "no Python ran during picking"


def test_candidates_release_the_gil():
    scene = mog.Scene.load(SEVEN)
    assert python_runs_during(lambda: mog.candidates(scene, positions=3000, orientations=36)), \
        "no Python ran during candidate generation"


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
