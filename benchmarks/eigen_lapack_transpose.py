"""ζ of the 274 cases where hqr and kernels.eigvals differ by more than 1e-12 in the 10,000-design check:
how far LAPACK on A (scipy.linalg.eigvals) and LAPACK on Aᵀ (kernels.eigvals) are apart there.

Usage::

    python -m robusthunt.analysis.eigen_check --n-designs 10000 --out diff.csv
    python benchmarks/eigen_lapack_transpose.py diff.csv
"""
import sys

import numpy as np
import pandas as pd
import scipy.linalg

from robusthunt.analysis import eigen_check
from robusthunt.analysis.indices import evaluator
from robusthunt.model import eigen, kernels, statespace, units

ev = evaluator()
df = pd.read_csv(sys.argv[1])
df["d"] = (df.zeta_hqr - df.zeta_lapack).abs()
big = df[df.d > 1e-12]
d = eigen_check.designs(10000, 2500, 16)
theta = statespace.design_coefficients(units.design_to_si(d))
rows = []
for r in big.itertuples():
    A = kernels.assemble(ev.basis(r.speed_kmh, r.conicity), theta[r.design_row])
    z_t = r.zeta_lapack   # dgeev on A^T (kernels.eigvals)
    s_sp = scipy.linalg.eigvals(A)   # dgeev on A
    s_h = eigen.eigvals_hqr(A)[0]
    zs = s_sp.real / np.abs(s_sp)
    zh = s_h.real / np.abs(s_h)
    j = np.argmin(np.abs(zs - z_t))
    k = np.argmin(np.abs(zh - z_t))
    rows.append((abs(zs[j] - z_t), abs(zh[k] - z_t), abs(zs[j] - zh[k])))
a = np.array(rows)
print(len(a), "cases with |dz(hqr - dgeev A^T)| > 1e-12")
print(f"|dz| scipy(A) vs dgeev(A^T): median {np.median(a[:, 0]):.2e} max {a[:, 0].max():.2e}; "
      f"cases > 1e-12: {(a[:, 0] > 1e-12).sum():d}")
print(f"|dz| hqr vs dgeev(A^T): median {np.median(a[:, 1]):.2e} max {a[:, 1].max():.2e}")
print(f"|dz| hqr vs scipy(A): median {np.median(a[:, 2]):.2e} max {a[:, 2].max():.2e}; "
      f"cases > 1e-12: {(a[:, 2] > 1e-12).sum():d}")
