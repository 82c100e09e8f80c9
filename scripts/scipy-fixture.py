"""Writes tests/math/fixtures/scipy-rotations.json: rotation vectors and matrices computed by
scipy.spatial.transform.Rotation, against which tests/math/scipy.test.js compares the math core.
Run with: python3 scripts/scipy-fixture.py (needs numpy and scipy; the output is committed)."""
import json
import math

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

rng = np.random.default_rng(2605)
angles = [0.0, 1e-12, 1e-8, 1e-5, 0.5, math.pi / 2, 2.0, math.pi - 1e-8, math.pi - 1e-10, math.pi]
axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, -2, 3], [-0.3, 0.1, 0.9]]
rotvecs = []
for theta in angles:
    for axis in axes:
        u = np.array(axis, dtype=float)
        rotvecs.append(list(theta * u / np.linalg.norm(u)))
for _ in range(200):
    u = rng.normal(size=3)
    rotvecs.append(list(rng.uniform(0, math.pi) * u / np.linalg.norm(u)))

cases = []
for v in rotvecs:
    m = Rotation.from_rotvec(v).as_matrix()
    back = Rotation.from_matrix(m).as_rotvec()
    # Column-major, as the math core stores matrices.
    cases.append({"phi": v, "R": list(m.T.flatten()), "phiOfR": list(back)})

with open("tests/math/fixtures/scipy-rotations.json", "w") as f:
    json.dump({"scipy": scipy.__version__, "cases": cases}, f, indent=0)
print(f"{len(cases)} cases from scipy {scipy.__version__}")
