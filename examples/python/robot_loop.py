#!/usr/bin/env python3
"""Drives a robot with mog's picking system, end to end, over a JSON connection.

usage: robot_loop.py [SCENE.json] [--seed N] [--pose-noise SXY,STH] [--max-attempts N] [--json]

The "robot" here is mog's simulated picking cell, in another process behind a small JSON
server on localhost (Python's http.server): GET /observe gives the camera's scene, POST
/execute takes a step in the robot's base frame (the fields of moveit_msgs/Grasp) and says
what the arm did. This process only sees that connection, as it would a real robot's:
mog.pick(cell=RemoteRobot(url), robot=ROBOT) runs the picking loop and its metrics on it.
Replace RemoteRobot's two methods by your robot's and camera's calls.

The server answers only 127.0.0.1, serves a bounded number of requests, and stops by
itself after --idle seconds without one (or when this process says stop).
"""

import argparse
import json
import multiprocessing
import sys
import urllib.request
from http.server import BaseHTTPRequestHandler, HTTPServer

import mog

# a UR5 whose base stands 0.55 m behind the table's -y edge, 2 cm below its top, axes
# along the table's: the table's pose in the base frame, X_BT.
ROBOT = {
    "base_from_table": [[1, 0, 0, 0.0], [0, 1, 0, 0.55], [0, 0, 1, 0.02], [0, 0, 0, 1]],
    "bin_drop": [0.45, 0.0, 0.15],
}

MAX_BODY_BYTES = 1 << 20


def serve(scene_path, seed, pose_noise, robot_block, max_requests, idle_s, port_out):
    """The stand-in robot: a simulated cell answering JSON on 127.0.0.1 (another process)."""
    scene = mog.Scene.load(scene_path) if scene_path else None
    robot = mog.Robot.from_dict(robot_block)
    cell = mog.SimulatedCell(scene, seed=seed, pose_noise=pose_noise, robot=robot)
    state = {"served": 0, "stop": False}

    class Handler(BaseHTTPRequestHandler):
        def reply(self, code, body):
            data = json.dumps(body).encode()
            self.send_response(code)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def do_GET(self):
            if self.path != "/observe":
                return self.reply(404, {"error": "unknown path " + self.path})
            return self.reply(200, cell.observe().to_dict())

        def do_POST(self):
            length = int(self.headers.get("Content-Length", "0"))
            if length > MAX_BODY_BYTES:
                return self.reply(413, {"error": "body too large"})
            body = json.loads(self.rfile.read(length) or b"{}")
            if self.path == "/stop":
                state["stop"] = True
                return self.reply(200, {})
            if self.path != "/execute":
                return self.reply(404, {"error": "unknown path " + self.path})
            try:
                return self.reply(200, cell.execute(body))  # the step as a robot gets it: JSON
            except mog.InputError as e:
                return self.reply(400, {"error": str(e)})

        def log_message(self, *args):  # quiet
            pass

    class Server(HTTPServer):
        def handle_timeout(self):  # idle_s without a request: the client is gone
            state["stop"] = True

    server = Server(("127.0.0.1", 0), Handler)
    server.timeout = idle_s
    port_out.put(server.server_address[1])
    while not state["stop"] and state["served"] < max_requests:
        server.handle_request()  # one request, or idle_s without any
        state["served"] += 1
    server.server_close()


class RemoteRobot:
    """The robot as mog.pick(cell=...) sees it: a camera (observe) and an arm (execute)."""

    def __init__(self, url, timeout_s=120):
        self.url = url
        self.timeout_s = timeout_s

    def call(self, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.url + path, data=data, headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=self.timeout_s) as response:
            return json.loads(response.read())

    def observe(self):
        # a scene dict (its "objects" empty once the table is clear), or a mog.Scene
        return self.call("/observe")

    def execute(self, step):
        # what a robot node would send its arm: grasp_pose, pre_grasp_approach, ... (docs/robot.md)
        return self.call("/execute", step.to_dict())

    def stop(self):
        self.call("/stop", {})


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", help="the table (default: the built-in 33-object table)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--pose-noise", default="0,0", help="the camera's error SXY,STH (m, rad)")
    parser.add_argument("--max-attempts", type=int, default=100)
    parser.add_argument("--idle", type=float, default=60.0, help="the server stops after this long without a request (s)")
    parser.add_argument("--json", action="store_true", help="print the run as `mog pick` prints it")
    args = parser.parse_args()
    noise = tuple(float(v) for v in args.pose_noise.split(","))

    # spawn: the server process starts clean, sharing nothing with this one but the port.
    context = multiprocessing.get_context("spawn")
    port = context.Queue()
    server = context.Process(target=serve, args=(args.scene, args.seed, noise, ROBOT, 4 * args.max_attempts + 8,
                                                 args.idle, port), daemon=True)
    server.start()
    robot = RemoteRobot(f"http://127.0.0.1:{port.get(timeout=60)}")
    try:
        run = mog.pick(cell=robot, robot=mog.Robot.from_dict(ROBOT), seed=args.seed, pose_noise=noise,
                       max_attempts=args.max_attempts)
    finally:
        try:
            robot.stop()
        except OSError:
            pass
        server.join(timeout=30)
        if server.is_alive():
            server.terminate()
    if args.json:
        print(json.dumps(run.to_dict()))
    else:
        for a in run.attempts_log:
            print(f"attempt {a.attempt}: {a.outcome}, group {','.join(a.group)}, picked {','.join(a.picked) or '-'}")
        print(f"{run.objects_picked} of {run.objects_total} picked in {run.attempts} attempts "
              f"({run.success_rate_percent:.1f} % successful); stop: {run.stop['reason']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
