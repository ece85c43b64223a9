# %% [markdown]
# # A small study with isoemp from Python
# How much does the dissimilarity weight v1 trade reach against likeness? Run the letter
# scene at three values of v1, watch the search, and compare. Cells (`# %%`) run in Jupyter
# or VS Code as a notebook, or the whole file with
# `PYTHONPATH=build/app/python /usr/bin/python3 examples/python_study.py`.

# %%
import os

import numpy as np

import isoemp

updates = int(os.environ.get("ISOEMP_EXAMPLE_UPDATES", "30"))
scene = isoemp.Scene.load("scenes/letter_a_planar3r.json")  # the shipped scene, from anywhere
print(scene.name, "on", os.path.basename(scene.robot.urdf), "with", scene.shape.basis,
      "basis functions")

# %% The demonstration and where the robot can reach
t, X = isoemp.load_demonstration(os.path.join(os.path.dirname(scene.path),
                                              scene.demonstration.file))
print(f"demonstration: {len(t)} samples over {t[-1]:.2f} s, "
      f"{np.ptp(X[:, 0]):.3f} x {np.ptp(X[:, 1]):.3f} m")
urdf = os.path.join(os.path.dirname(scene.path), scene.robot.urdf)  # relative to the scene
tip = isoemp.fk(urdf, np.zeros(3))
print("tip at zero:", tip[:3, 3])

# %% The sweep, with a live line per tenth of the search
rows = []
for v1 in (0.3, 1.0, 3.0):
    scene.weights.v1 = v1

    def progress(k, cost):
        if k % max(1, updates // 5) == 0:
            print(f"  v1={v1} update {k}: total {cost['total']:.4g}")
        return True  # False would stop the search here

    r = isoemp.run(scene, updates=updates, seed=1, on_update=progress)
    deviation = np.linalg.norm(r.X_H - r.X_D, axis=1).mean()
    rows.append((v1, r.cost["total"]["result"], r.e.mean(), deviation))

# %% The table
print(f"{'v1':>5} {'total':>10} {'mean IK error m':>16} {'mean deviation m':>17}")
for v1, total, e, d in rows:
    print(f"{v1:>5} {total:>10.4g} {e:>16.4g} {d:>17.4g}")
best = min(rows, key=lambda row: row[2])
print("best v1 for reach:", best[0])
