"""Independent UCS map of the built-in 8-DOF rotor, for cli/tests/fixtures/ucs_eight_dof.json.

The shaft-only matrices come from `rotorgen matrices eight-dof --json` with every bearing
coefficient set to 0 through a parameter file (the model's own parameters, not the runtime's
bearing replacement); each stiffness k is added at (x1, y1) and (x3, y3) here. The critical
speeds are the positive real roots mu = Omega^2 of det(K - mu (M - iG)) = 0, found with
scipy's generalized (QZ) eigenvalue solver, not the Cholesky/Hermitian route of the runtime.

Run from the repository root: python3 scripts/ucs_fixture.py
"""
import json
import subprocess
import tempfile

import numpy as np
import scipy.linalg

FIELDS = ["kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"]
params = "".join(f"[bearing{b}]\n" + "".join(f"{f} = 0.0\n" for f in FIELDS) for b in (1, 2))
with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
    f.write(params)
out = subprocess.run(
    ["cargo", "run", "-q", "-p", "rotorgen-cli", "--", "--json", "matrices", "eight-dof",
     "--params", f.name],
    check=True, capture_output=True, text=True).stdout
mats = json.loads(out)
dofs = mats["dofs"]
M, G, K0 = (np.array(mats[k]) for k in ("M", "G", "K"))
stiffness = list(np.logspace(5, 10, 11))
speeds = []
for k in stiffness:
    K = K0.copy()
    for d in ("x1", "y1", "x3", "y3"):
        i = dofs.index(d)
        K[i, i] += k
    mu = scipy.linalg.eigvals(K, M - 1j * G)
    mu = mu[np.isfinite(mu)]
    real = sorted(m.real for m in mu if abs(m.imag) <= 1e-9 * abs(m) and m.real > 0)
    speeds.append([float(np.sqrt(m) * 30 / np.pi) for m in real])
json.dump({"model": "eight-dof", "stiffness_n_per_m": [float(k) for k in stiffness],
           "critical_speeds_rpm": speeds},
          open("cli/tests/fixtures/ucs_eight_dof.json", "w"), indent=1)
print(speeds[0], speeds[-1])
