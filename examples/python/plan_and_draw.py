#!/usr/bin/env python3
"""Plans a multi-object push-grasp with mog and draws it with matplotlib.

usage: plan_and_draw.py [SCENE.json] [--group a,b] [--out grasp.png]

Without a scene it uses mog's built-in default scene; without --out it opens a window.
"""

import argparse
import math

import matplotlib

import mog


def jaw_corners(grasp, gripper, side):
    """The open jaw on `side` (+1 left, -1 right) as 4 corners in the table frame (m)."""
    x, y, theta = grasp
    ax, ay = math.cos(theta), math.sin(theta)   # closing axis, right jaw -> left jaw
    bx, by = -ay, ax                              # across the jaws
    d = side * (gripper.opening + gripper.plate_thickness) / 2
    cx, cy = x + d * ax, y + d * ay
    ht, hl = gripper.plate_thickness / 2, gripper.plate_length / 2
    return [(cx + sa * ht * ax + sb * hl * bx, cy + sa * ht * ay + sb * hl * by)
            for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", help="scene JSON file (default: the built-in default scene)")
    parser.add_argument("--group", help="ids of the objects to grasp, a,b,c (default: every object)")
    parser.add_argument("--out", help="write the picture to this file (PNG, SVG, PDF) instead of showing it")
    args = parser.parse_args()
    if args.out:
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    scene = mog.Scene.load(args.scene) if args.scene else mog.Scene.default()
    plan = mog.plan(scene, group=args.group)
    print(f"found: {plan.found}, grasp: {plan.grasp}, simulated {plan.simulated} of "
          f"{plan.candidates['collision_free']} collision-free candidates in {plan.planning_time_s:.3f} s")

    fig, ax = plt.subplots(figsize=(6, 6))
    for obj in scene.objects:
        ax.add_patch(Polygon(obj.vertices, closed=True, facecolor=obj.shape.color, edgecolor="#333333", alpha=0.85))
        cx, cy = obj.vertices.mean(axis=0)
        ax.annotate(obj.id, (cx, cy), ha="center", va="center", fontsize=9)
    if plan.found:
        for side in (1, -1):
            ax.add_patch(Polygon(jaw_corners(plan.grasp, scene.gripper, side), closed=True, facecolor="#1f2937"))
        x, y, theta = plan.grasp
        half = scene.gripper.opening / 2
        ax.plot([x - half * math.cos(theta), x + half * math.cos(theta)],
                [y - half * math.sin(theta), y + half * math.sin(theta)], "--", color="#0369a1", lw=1)
        title = f"planned grasp ({x * 1e3:.1f} mm, {y * 1e3:.1f} mm, {math.degrees(theta):.0f} deg)"
    else:
        title = "no grasp found"
    ax.set_title(title)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.15)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if args.out:
        fig.savefig(args.out, dpi=100)
        print(f"wrote {args.out}")
    else:
        plt.show()
    return 0 if plan.found else 1


if __name__ == "__main__":
    raise SystemExit(main())
