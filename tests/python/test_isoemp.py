"""The Python module against the CLI (run from ctest: Python.Module)."""
import json
import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import isoemp

CLI = os.environ["ISOEMP_CLI"]
ASSETS = os.environ["ISOEMP_ASSETS_SOURCE"]
LETTER = os.path.join(ASSETS, "scenes/letter_a_planar3r.json")
PLANAR = os.path.join(ASSETS, "robots/planar3r.urdf")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        return header, np.array([[float(x) for x in line.split(",")] for line in f])


def test_run_equals_the_cli_for_the_same_seed(tmp_path):
    r = isoemp.run(LETTER, updates=3, rollouts=6, seed=7, threads=2, out=tmp_path / "py")
    p = cli("run", LETTER, "--updates", "3", "--rollouts", "6", "--seed", "7", "--quiet",
            "--out", str(tmp_path / "cli"))
    assert p.returncode == 0, p.stderr
    for name in ("joints.csv", "trajectory.csv", "joint_trajectory.yaml"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text(), name
    header, joints = read_csv(tmp_path / "cli" / "joints.csv")
    assert r.joint_names == header[1:]
    np.testing.assert_array_equal(r.q, joints[:, 1:])
    np.testing.assert_array_equal(r.t, joints[:, 0])
    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    for key in ("result", "initial", "best", "T_WD", "theta_L", "mean_ik_error_m", "limits"):
        assert r.summary[key] == summary[key], key
    assert r.cost["total"]["result"] == summary["result"]["total"]
    assert r.cost["ik"]["initial"] == summary["initial"]["ik"]
    np.testing.assert_array_equal(r.T_WD, np.array(summary["T_WD"]))
    _, costs = read_csv(tmp_path / "cli" / "costs.csv")
    np.testing.assert_array_equal(r.costs["total"], costs[:, 1])
    # Another thread count, the same result.
    again = isoemp.run(isoemp.Scene.load(LETTER), updates=3, rollouts=6, seed=7, threads=1)
    np.testing.assert_array_equal(again.q, r.q)


def test_arrays_have_the_right_shapes():
    r = isoemp.run(LETTER, updates=2, rollouts=4)
    T = 240
    assert r.t.shape == (T,) and r.e.shape == (T,)
    assert r.q.shape == (T, 3)
    for X in (r.X_W, r.X_D, r.X_H):
        assert X.shape == (T, 3) and X.dtype == np.float64
    assert r.T_WD.shape == (4, 4)
    assert set(r.cost) == {"total", "ik", "dissimilarity", "collision", "via_point",
                           "joint_acceleration", "limits"}
    assert all(v.shape == (3,) for v in r.costs.values())
    assert list(r.costs["update"]) == [0, 1, 2]
    assert isinstance(r.summary, dict) and r.summary["samples"] == T


def test_on_update_sees_every_update_and_can_stop_the_search():
    seen = []

    def on_update(k, cost):
        seen.append((k, cost["total"]))
        return k < 2

    r = isoemp.run(LETTER, updates=50, rollouts=4, on_update=on_update)
    assert [k for k, _ in seen] == [0, 1, 2]
    assert r.stopped and len(r.costs["total"]) == 3
    assert [c for _, c in seen] == list(r.costs["total"])
    # An exception in the callback comes out of run.
    with pytest.raises(ZeroDivisionError):
        isoemp.run(LETTER, updates=3, rollouts=4, on_update=lambda k, c: 1 / 0)


def test_the_search_runs_without_the_gil():
    done = threading.Event()
    ticks = []

    def search():
        isoemp.run(LETTER, updates=40, rollouts=8, threads=1)
        done.set()

    t = threading.Thread(target=search)
    t.start()
    while not done.is_set():
        ticks.append(1)  # only runs while the search has let go of the GIL
        done.wait(0.001)
    t.join()
    assert len(ticks) > 5  # a held GIL would allow one or two (before and after)


def test_errors_are_exceptions_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"robot": {"urdf": PLANAR},
                               "demonstration": {"file": os.path.join(ASSETS, "demos/letter_a.csv")},
                               "weights": {"w": -1}}))
    p = cli("run", str(bad), "--quiet")
    assert p.returncode == 2
    with pytest.raises(isoemp.Error) as e:
        isoemp.run(str(bad))
    assert p.stderr == f"isoemp: {e.value}\n"
    assert "weights.w: expected a number >= 0" in str(e.value)
    assert isinstance(e.value, ValueError)
    p = cli("fk", PLANAR, "--q", "1,2")
    with pytest.raises(isoemp.Error) as e:
        isoemp.fk(PLANAR, [1, 2])
    assert p.stderr.replace("--q", "q") == f"isoemp: {e.value}\n"
    with pytest.raises(isoemp.Error, match="cannot open"):
        isoemp.Scene.load(tmp_path / "missing.json")
    with pytest.raises(isoemp.Error, match="unknown option 'colour'"):
        isoemp.load_demonstration(os.path.join(ASSETS, "demos/letter_a.csv"), colour="red")


def test_scene_attribute_and_dict_access_and_save(tmp_path):
    scene = isoemp.Scene.load(LETTER)
    assert scene.weights.v1 == scene["weights"]["v1"]
    assert scene.optimizer.updates == json.loads(open(LETTER).read())["optimizer"]["updates"]
    scene.weights.v1 = 3.5
    scene["optimizer"]["seed"] = 11
    scene.save(tmp_path / "sub" / "mine.json")
    again = isoemp.Scene.load(tmp_path / "sub" / "mine.json")
    assert again.weights.v1 == 3.5 and again.optimizer.seed == 11
    urdf = os.path.normpath(os.path.join(tmp_path / "sub", again.robot.urdf))
    assert os.path.samefile(urdf, PLANAR)
    scene.weights.w = -2
    with pytest.raises(isoemp.Error, match="weights.w"):
        scene.check()


def test_fk_ik_and_demonstrations_match_the_cli():
    q = [0.3, -0.2, 0.5]
    p = cli("fk", PLANAR, "--q", ",".join(map(str, q)))
    out = json.loads(p.stdout)
    T = isoemp.fk(PLANAR, q)
    assert T.shape == (4, 4)
    np.testing.assert_allclose(T[:3, 3], out["position"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(T[:3, :3], out["rotation"], rtol=0, atol=1e-12)
    path = isoemp.fk(PLANAR, np.array([q, [0, 0, 0]]))
    assert path.shape == (2, 4, 4) and abs(path[1, 0, 3] - 1.2) < 1e-12
    ik = isoemp.ik(PLANAR, [0.6, 0.5, 0.0])
    p = cli("ik", PLANAR, "--position", "0.6,0.5,0")
    assert ik["converged"] and ik["q"].shape == (3,)
    np.testing.assert_array_equal(ik["q"], json.loads(p.stdout)["q"])
    t, X = isoemp.load_demonstration(os.path.join(ASSETS, "demos/letter_a.csv"))
    assert t.shape == (240,) and X.shape == (240, 3) and t[0] == 0.0
    t2, X2 = isoemp.load_demonstration(os.path.join(ASSETS, "demos/letter_a.csv"),
                                       resample_samples=100, origin="first")
    assert X2.shape == (100, 3) and np.all(X2[0] == 0.0)


def test_the_example_script_runs(tmp_path):
    example = os.path.join(os.environ["ISOEMP_SOURCE_DIR"], "examples/python_study.py")
    p = subprocess.run([sys.executable, example], capture_output=True, text=True, cwd=tmp_path,
                       env={**os.environ, "ISOEMP_EXAMPLE_UPDATES": "2"})
    assert p.returncode == 0, p.stderr
    assert "v1" in p.stdout and "best v1" in p.stdout


def test_retime_times_a_joint_path_within_the_limits(tmp_path):
    # A 3R path one second long, then retimed: follow keeps it (within its limits), fastest
    # runs it at the limits, and the CLI gives the same samples.
    t = np.linspace(0.0, 1.0, 101)
    q = np.stack([0.5 * (1 - np.cos(np.pi * t)), 0.2 * t, -0.1 * t], axis=1)
    t1, q1 = isoemp.retime(t, q, PLANAR, mode="follow")
    np.testing.assert_array_equal(q1, q)
    t2, q2 = isoemp.retime(t, q, PLANAR, mode="fastest", rate=200)
    assert q2.shape[1] == 3 and abs(t2[1] - 0.005) < 1e-12
    assert t2[-1] < 1.0 and np.abs(q2[-1] - q[-1]).max() < 1e-12
    csv = tmp_path / "path.csv"
    np.savetxt(csv, np.column_stack([t, q]), delimiter=",", comments="",
               header="t,joint_1,joint_2,joint_3")
    cli("retime", "--joints", str(csv), "--urdf", PLANAR, "--mode", "fastest", "--rate", "200",
        "--out", str(tmp_path / "out.csv"))
    _, cli_q = read_csv(tmp_path / "out.csv")
    np.testing.assert_allclose(cli_q[:, 1:], q2, rtol=0, atol=1e-12)
    # A jerk limit, from Python and the CLI alike: the third differences keep it.
    t3, q3 = isoemp.retime(t, q, PLANAR, mode="fastest", rate=200, jerk=50.0)
    jerk = np.diff(q3, n=3, axis=0) / (t3[1] - t3[0]) ** 3
    assert np.abs(jerk).max() <= 50.0 * 1.01 and t3[-1] > t2[-1]
    cli("retime", "--joints", str(csv), "--urdf", PLANAR, "--mode", "fastest", "--rate", "200",
        "--jerk", "50", "--out", str(tmp_path / "jerk.csv"))
    _, cli_q3 = read_csv(tmp_path / "jerk.csv")
    np.testing.assert_allclose(cli_q3[:, 1:], q3, rtol=0, atol=1e-12)
    with pytest.raises(isoemp.Error, match="jerk"):
        isoemp.retime(t, q, PLANAR, jerk=-1.0)
    with pytest.raises(isoemp.Error, match="increasing"):
        isoemp.retime(t[::-1], q, PLANAR)
    with pytest.raises(isoemp.Error, match="columns"):
        isoemp.retime(t, q[:, :2], PLANAR)


def test_help_documents_every_public_name():
    """help(isoemp) says what each public class, method and function is, and the compiled
    module's functions carry more than pybind11's bare signature."""
    import inspect
    import pydoc

    text = pydoc.render_doc(isoemp, renderer=pydoc.plaintext)
    assert "map a human demonstration onto a robot arm" in text
    for name in isoemp.__all__:
        obj = getattr(isoemp, name)
        assert inspect.getdoc(obj), f"isoemp.{name} has no docstring"
        assert name in text
        if inspect.isclass(obj) and obj is not isoemp.Error:
            for member, value in vars(obj).items():
                if callable(value) or isinstance(value, classmethod):
                    if member.startswith("_") and member != "__init__":
                        continue
                    assert inspect.getdoc(getattr(obj, member)), f"isoemp.{name}.{member}"
    assert "Bad input" in isoemp.Error.__doc__
    compiled = isoemp._isoemp
    for name, value in vars(compiled).items():
        if callable(value) and not name.startswith("_") and value is not isoemp.Error:
            lines = [l for l in (value.__doc__ or "").strip().split("\n") if l.strip()]
            assert len(lines) >= 2, f"isoemp._isoemp.{name}: no docstring beyond its signature"
