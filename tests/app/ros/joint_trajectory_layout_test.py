"""joint_trajectory.yaml against the trajectory_msgs/msg/JointTrajectory layout.

ROS cannot run here, so this reads the files as `ros2 topic pub` does (PyYAML safe_load) and
fills the message the way rosidl_runtime_py.set_message_fields does: every key must be a field
of the message, and every value of the field's type.

usage: joint_trajectory_layout_test.py ISOEMP ASSETS_DIR WORK_DIR
"""
import csv
import math
import os
import shutil
import subprocess
import sys

import yaml

# The message definitions (trajectory_msgs/msg/JointTrajectory.msg, JointTrajectoryPoint.msg,
# std_msgs/msg/Header.msg, builtin_interfaces/msg/Time.msg and Duration.msg), in field order.
TIME = {"sec": "int32", "nanosec": "uint32"}
HEADER = {"stamp": TIME, "frame_id": "string"}
POINT = {"positions": "float64[]", "velocities": "float64[]", "accelerations": "float64[]",
         "effort": "float64[]", "time_from_start": TIME}
JOINT_TRAJECTORY = {"header": HEADER, "joint_names": "string[]", "points": [POINT]}


def fill(layout, value, where):
    """Checks value against layout as set_message_fields would take it."""
    if isinstance(layout, dict):
        assert isinstance(value, dict), f"{where}: expected a mapping"
        assert list(value) == list(layout), f"{where}: fields {list(value)} != {list(layout)}"
        for k in layout:
            fill(layout[k], value[k], f"{where}.{k}")
    elif isinstance(layout, list):
        assert isinstance(value, list), f"{where}: expected a sequence"
        for i, v in enumerate(value):
            fill(layout[0], v, f"{where}[{i}]")
    elif layout.endswith("[]"):
        assert isinstance(value, list), f"{where}: expected a sequence"
        for i, v in enumerate(value):
            fill(layout[:-2], v, f"{where}[{i}]")
    elif layout == "float64":
        assert type(value) is float, f"{where}: expected a float, got {value!r}"
    elif layout == "int32":
        assert type(value) is int and -2**31 <= value < 2**31, f"{where}: {value!r}"
    elif layout == "uint32":
        assert type(value) is int and 0 <= value < 2**32, f"{where}: {value!r}"
    elif layout == "string":
        assert isinstance(value, str), f"{where}: expected a string, got {value!r}"
    else:
        raise AssertionError(layout)


def check(path, names, q=None, step=None):
    with open(path) as f:
        msg = yaml.safe_load(f)
    fill(JOINT_TRAJECTORY, msg, os.path.basename(path))
    assert msg["joint_names"] == names, msg["joint_names"]
    points = msg["points"]
    n = len(names)
    times = [p["time_from_start"]["sec"] + 1e-9 * p["time_from_start"]["nanosec"] for p in points]
    for i, p in enumerate(points):
        assert p["time_from_start"]["nanosec"] < 10**9
        for key in ("positions", "velocities", "accelerations"):
            assert len(p[key]) == n, (i, key)
        assert p["effort"] == []
    assert times[0] == 0.0 and all(b > a for a, b in zip(times, times[1:]))
    dt = step if step else times[1] - times[0]
    for a, b in zip(times, times[1:]):
        assert abs(b - a - dt) < 2e-9, (a, b, dt)
    pos = [p["positions"] for p in points]
    if q is not None:
        assert pos == q, "positions differ from joints.csv"
    # Velocities and accelerations: the limits' finite differences of the positions.
    T = len(pos)
    for t in range(T):
        for j in range(n):
            if 0 < t < T - 1:
                v = (pos[t + 1][j] - pos[t - 1][j]) / (2 * dt)
            elif t == 0:
                v = (pos[1][j] - pos[0][j]) / dt
            else:
                v = (pos[T - 1][j] - pos[T - 2][j]) / dt
            tt = min(max(t, 1), T - 2)
            a = (pos[tt + 1][j] - 2 * pos[tt][j] + pos[tt - 1][j]) / (dt * dt)
            scale = 1 + abs(v)
            assert abs(points[t]["velocities"][j] - v) < 1e-6 * scale, (t, j)
            assert abs(points[t]["accelerations"][j] - a) < 1e-6 * (1 + abs(a)), (t, j)
    return msg


def main():
    isoemp, assets, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "letter")
    subprocess.run([isoemp, "run", os.path.join(assets, "scenes/letter_a_planar3r.json"),
                    "--updates", "1", "--rollouts", "4", "--quiet", "--out", out], check=True)
    with open(os.path.join(out, "joints.csv")) as f:
        rows = list(csv.reader(f))
    names = rows[0][1:]
    assert names == ["joint_1", "joint_2", "joint_3"], names
    q = [[float(x) for x in r[1:]] for r in rows[1:]]
    msg = check(os.path.join(out, "joint_trajectory.yaml"), names, q)
    assert len(msg["points"]) == len(q) == 240
    # The export at a controller's rate: 4 ms steps, the same end points.
    subprocess.run([isoemp, "export", out, "--rate", "250"], check=True)
    r = check(os.path.join(out, "joint_trajectory_250hz.yaml"), names, None, 0.004)
    assert r["points"][0]["positions"] == q[0] and r["points"][-1]["positions"] == q[-1]
    duration = (len(q) - 1) * float(rows[2][0])
    assert len(r["points"]) == math.ceil(duration * 250 - 1e-9) + 1
    # The exported YAML is the file every result gets.
    subprocess.run([isoemp, "export", out, "--out", os.path.join(work, "again.yaml")], check=True)
    assert open(os.path.join(work, "again.yaml")).read() == \
        open(os.path.join(out, "joint_trajectory.yaml")).read()
    print("joint_trajectory.yaml matches trajectory_msgs/msg/JointTrajectory")


if __name__ == "__main__":
    main()
