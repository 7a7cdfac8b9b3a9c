"""mog: multi-object push-grasp planning for convex objects in the plane.

A Python face of the mog C++ library (the system of "Multi-Object Grasping in the Plane",
Agboh, Ichnowski, Goldberg, Dogar, ISRR 2022). Scenes come from files, JSON text or dicts;
check, candidates, plan, simulate and pick (the picking system clearing a table in the
simulated cell) return typed results whose attributes are the fields of the mog CLI's JSON,
and whose to_dict() is that JSON; render_rgbd gives the picking cell camera's RGB-D frame of a
table as numpy arrays. Bad input raises mog.InputError, a ValueError with the CLI's message.
Units are SI: metres, radians, newtons, seconds.

    import mog
    scene = mog.Scene.load("data/scenes/default.json")
    p = mog.plan(scene, method="gp", seed=0)
    if p.found:
        x, y, theta = p.grasp
    run = mog.pick(mog.Scene.generate("paper-table", seed=3, objects=8), record=True)
    print(run.success_rate_percent, run.pph)
    open("run.html", "w").write(mog.replay_html(run))
    color, depth, camera = mog.render_rgbd(scene, mog.Camera.default(height=0.85), seed=1)

    # your own camera and robot: one step at a time, grasps in the robot's frame
    picker = mog.Picker("multi", seed=0, robot=mog.Robot(base_from_table))
    step = picker.next(observed_scene)       # a Step, or None (picker.stop says why)
    picker.report(step, ["r_1", "y_1"])      # or True / False, or skip: the next scene tells
"""

from mog._mog import (
    Attempt,
    Camera,
    CameraRenderer,
    Candidate,
    Candidates,
    Check,
    Execution,
    Frame,
    Gripper,
    InputError,
    Library,
    Picker,
    Picking,
    Plan,
    Robot,
    Scene,
    SceneObject,
    Shape,
    SimulatedCell,
    Simulation,
    Step,
    __version__,
    candidates,
    check,
    library,
    perceive,
    pick,
    plan,
    render_rgbd,
    replay_html,
    simulate,
    timing_keys,
)

__all__ = [
    "Attempt",
    "Camera",
    "CameraRenderer",
    "Candidate",
    "Candidates",
    "Check",
    "Execution",
    "Frame",
    "Gripper",
    "InputError",
    "Library",
    "Picker",
    "Picking",
    "Plan",
    "Robot",
    "Scene",
    "SceneObject",
    "Shape",
    "SimulatedCell",
    "Simulation",
    "Step",
    "__version__",
    "candidates",
    "check",
    "library",
    "perceive",
    "pick",
    "plan",
    "render_rgbd",
    "replay_html",
    "simulate",
    "timing_keys",
]

# the classes live in the extension mog._mog; they belong to the package.
for _name in __all__:
    _obj = globals()[_name]
    if isinstance(_obj, type):
        _obj.__module__ = __name__
del _name, _obj
