"""isoemp: map a human demonstration onto a robot arm (ISOEMP, Maeda et al. 2016).

The engine's nouns with numpy in and out:

    import isoemp
    scene = isoemp.Scene.load("scenes/golf_lwr4.json")   # shipped scenes by name, too
    scene.weights.v1 = 10                                # or scene["weights"]["v1"] = 10
    result = isoemp.run(scene, updates=20, seed=1, on_update=lambda k, cost: cost["total"] > 50)
    result.q            # T x n joint path, result.t its times
    result.cost["ik"]   # {"initial": ..., "result": ...}

Bad input raises isoemp.Error (a ValueError) with the message the CLI prints.
"""
import json
import os

import numpy as np

from . import _isoemp
from ._isoemp import Error

__all__ = ["Error", "Scene", "Result", "run", "fk", "ik", "load_demonstration", "retime", "assets_dir"]


def assets_dir():
    """The shipped robots, demos and scenes: PREFIX/share/isoemp, or the source tree's."""
    env = os.environ.get("ISOEMP_ASSETS")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for up in ("../../../../share/isoemp",   # PREFIX/lib/python3/dist-packages/isoemp
               "../../share/isoemp"):        # build/app/python/isoemp -> build/app/share
        candidate = os.path.normpath(os.path.join(here, up))
        if os.path.isdir(os.path.join(candidate, "scenes")):
            return candidate
    return ""


def _shipped_or_given(path):
    path = os.fspath(path)
    if os.path.exists(path) or os.path.isabs(path):
        return path
    shipped = os.path.join(assets_dir(), path)
    return shipped if assets_dir() and os.path.isfile(shipped) else path


class _Node(dict):
    """A JSON object with attribute access to its keys (scene.weights.v1)."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key) from None

    def __setattr__(self, key, value):
        self[key] = _wrap(value)

    def __setitem__(self, key, value):
        super().__setitem__(key, _wrap(value))


def _wrap(value):
    if isinstance(value, dict) and not isinstance(value, _Node):
        node = _Node()
        for k, v in value.items():
            node[k] = v
        return node
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


class Scene(_Node):
    """A scene file: every key (defaults filled in) by attribute or as a dict."""

    def __init__(self, data=None, path="scene.json"):
        """A scene from `data` (the JSON object as a dict); `path` is where it lives, so that
        its relative file paths resolve from that folder."""
        super().__init__()
        object.__setattr__(self, "path", os.path.abspath(path))
        for k, v in (data or {}).items():
            self[k] = v

    def __setattr__(self, key, value):
        if key == "path":
            object.__setattr__(self, key, value)
        else:
            super().__setattr__(key, value)

    @classmethod
    def load(cls, path):
        """The scene file at `path` (or a shipped one by name, e.g. "scenes/golf_lwr4.json"),
        every default filled in. Raises Error naming the JSON path of anything wrong."""
        path = _shipped_or_given(path)
        return cls(json.loads(_isoemp.scene_json(path)), path)

    def to_json(self):
        """The scene as JSON text, as a scene file holds it."""
        return json.dumps(self, indent=2)

    def check(self):
        """Raises Error naming the JSON path of anything wrong, as loading the file would."""
        _isoemp.check_scene(self.to_json(), self.path)

    def save(self, path):
        """Writes the scene to `path`, its relative file paths rewritten to still point at the
        same files; this Scene then lives there."""
        path = os.path.abspath(os.fspath(path))
        saved = _isoemp.save_scene(self.to_json(), self.path, path)
        object.__setattr__(self, "path", path)
        self.clear()
        for k, v in json.loads(saved).items():
            self[k] = v


_TERMS = ["total", "ik", "dissimilarity", "collision", "via_point", "joint_acceleration", "limits"]


class Result:
    """What isoemp.run delivers (the files `isoemp run` writes hold the same).

    t (K), q (K x n): the delivered timing, as joints.csv; path_t (T), path_q (T x n): the
    search's path on the demonstration's clock, with X_W, X_D, X_H (T x 3), e (T); T_WD (4 x 4),
    joint_names,
    cost: {term: {"initial": c0, "result": c}}, summary: summary.json as a dict,
    costs: {"update", "total", "ik", ..., "seconds": one value per update}, stopped: the
    on_update callback ended the search.
    """

    def __init__(self, raw):
        """Made by isoemp.run from the engine's answer."""
        for key in ("t", "q", "path_t", "path_q", "X_W", "X_D", "X_H", "e", "T_WD", "joint_names",
                    "stopped"):
            setattr(self, key, raw[key])
        self.cost = {term: {"initial": raw["initial"][term], "result": raw["result"][term]}
                     for term in _TERMS}
        self.summary = json.loads(raw["summary_json"])
        columns = ["update"] + _TERMS + ["seconds"]
        self.costs = {name: np.array(raw["costs"][:, i]) for i, name in enumerate(columns)}
        self.costs["update"] = self.costs["update"].astype(int)

    def __repr__(self):
        return (f"<isoemp.Result {len(self.t)} samples x {self.q.shape[1]} joints, "
                f"cost {self.cost['total']['initial']:.6g} -> {self.cost['total']['result']:.6g}>")


def run(scene, updates=None, rollouts=None, seed=None, threads=None, out=None, on_update=None):
    """Runs the ISOEMP search of `scene` (a path or a Scene) like `isoemp run`.

    updates, rollouts, seed override the scene's optimizer block; threads: worker threads
    (default one per core; the result is the same for any count); out: also write the
    results folder there. on_update(k, cost) is called after every update with the clean
    roll-out's cost breakdown (a dict); returning False stops the search. The search runs
    without the GIL.
    """
    if not isinstance(scene, Scene):
        scene = Scene.load(scene)
    raw = _isoemp.run(scene.to_json(), scene.path, updates, rollouts, seed,
                      0 if threads is None else int(threads), "" if out is None else os.fspath(out),
                      on_update)
    return Result(raw)


def fk(urdf, q, tip=None, base=None):
    """Forward kinematics: the tip frame in the base frame as a 4 x 4 matrix; for q of shape
    (T, n) an array (T, 4, 4)."""
    q = np.asarray(q, dtype=float)
    if q.ndim not in (1, 2):
        raise Error(f"q: expected one configuration (n,) or a path (T, n), got shape {q.shape}")
    many = q.ndim == 2
    out = _isoemp.fk(os.fspath(_shipped_or_given(urdf)), q.reshape(-1, 1) if not many else q,
                     many, base or "", tip or "")
    return np.array(out)


def ik(urdf, position, rpy=None, seed=None, tip=None, base=None, method="lm", tolerance=1e-6,
       max_iterations=100, restarts=20, orientation_weight=1.0):
    """Inverse kinematics like `isoemp ik`: {"q": array, "error", "iterations", "converged"}.
    Position only without rpy; the full pose (R = Rz(y) Ry(p) Rx(r)) with it."""
    def vector(v, name, n=None):
        a = np.asarray(v, dtype=float).reshape(-1)
        if n is not None and a.size != n:
            raise Error(f"{name}: expected {n} numbers, got {a.size}")
        return a
    return _isoemp.ik(os.fspath(_shipped_or_given(urdf)), vector(position, "position", 3),
                      None if rpy is None else vector(rpy, "rpy", 3),
                      None if seed is None else vector(seed, "seed"), base or "", tip or "",
                      method, tolerance, max_iterations, restarts, orientation_weight)


def load_demonstration(path, **options):
    """A capture (CSV, TRC, C3D, BVH) prepared as a scene's demonstration block would:
    returns (t, X), t (T,) seconds from 0 and X (T, 3) metres. Options: format, marker,
    markers, joint, up_axis, units, rate, trim=(start, end), resample_samples,
    resample_rate, max_gap, smooth, origin."""
    return _isoemp.load_demonstration(os.fspath(_shipped_or_given(path)), options)


def retime(t, q, urdf, mode="follow", tip=None, base=None, rate=0.0, grid=0, torque=True,
           velocity_scale=1.0, acceleration=None, jerk=None):
    """A joint path timed within the robot's limits, like `isoemp retime --joints`: t (T,)
    seconds, q (T, n) in the chain's joint order; returns (t, q) sampled evenly at `rate` Hz
    (0: the path's own). mode: "follow" (its own pace, slowed where a limit binds),
    "fastest" (time-optimal) or "fixed". acceleration: a limit for every joint [rad/s^2],
    "none", or None for the 5 x velocity rule. jerk: a limit for every joint [rad/s^3], or
    None for none."""
    t = np.asarray(t, dtype=float).reshape(-1)
    q = np.asarray(q, dtype=float)
    if q.ndim != 2:
        raise Error(f"retime: q: expected an array (T, n), got shape {q.shape}")
    if isinstance(acceleration, str):
        if acceleration != "none":
            raise Error(f"retime: acceleration: expected a number, 'none' or None, got {acceleration!r}")
        acceleration = 0.0
    return _isoemp.retime(t, q, os.fspath(_shipped_or_given(urdf)), mode, base or "", tip or "",
                          float(rate), int(grid), bool(torque), float(velocity_scale),
                          None if acceleration is None else float(acceleration),
                          None if jerk is None else float(jerk))
