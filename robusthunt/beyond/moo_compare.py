"""Where the designs found by NSGA-II lie beside the DOE's (beyond the paper): do they show
the DOE's matching tendencies of Section 3 (:func:`matching_rules_compare`)?

The search itself, its histories and evaluations-to-k are in :mod:`robusthunt.moo`,
which imports nothing from here but :func:`matching_rules_compare` (notebook 05 calls
it as ``moo.matching_rules_compare``).  Designs in the paper's units (kN/mm, kN s/m).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..analysis.designspace import DesignSpace, load_design_space
from ..model import units

PARAMETERS: tuple[str, ...] = units.DESIGN_COLUMNS

RULE_PAIRS: tuple[tuple[str, str], ...] = tuple((a, b) for i, a in enumerate(PARAMETERS) for b in PARAMETERS[i + 1:])
"""All 15 parameter pairs (the paper's rules are stated on kpx–csx, kpx–kpy, csy–kncsx …)."""


def matching_rules_compare(doe_passed: pd.DataFrame, ga_designs: pd.DataFrame, space: DesignSpace | None = None,
                           alpha: float = 0.05) -> dict[str, pd.DataFrame]:
    """Do the GA's feasible designs follow the DOE's matching tendencies (Section 3)?

    Both inputs: designs with the columns kpx … kncsy (paper units); duplicates of the
    GA are dropped.  Note that the two samples differ by construction: the DOE's passing
    designs are a uniform sample of the feasible region, the GA's concentrate near its
    Pareto front — the comparison shows *where* the GA looks, not an error.

    Parameters
    ----------
    doe_passed : pd.DataFrame
        The DOE's passing designs (columns kpx … kncsy, paper units).
    ga_designs : pd.DataFrame
        The GA's feasible designs (same columns).
    space : DesignSpace | None, default None
        The design space; ``None`` for Table 2.
    alpha : float, default 0.05
        Significance level of the DOE's Spearman ρ.

    Returns
    -------
    dict of DataFrames
        ``bins``: share of each set's designs in each Table 2 interval (1–5) per parameter;
        ``distance``: per parameter, the total-variation distance ``½ Σ |p − q|`` of the two
        interval distributions (0 same, 1 disjoint) and each set's modal interval;
        ``correlations``: Spearman ρ (and p) of every parameter pair in each set, whether
        the signs agree, and whether the DOE's ρ is significant at ``alpha``.
    """
    from scipy.stats import spearmanr

    from ..search import discrete

    space = space if space is not None else load_design_space()
    a = doe_passed[list(PARAMETERS)].reset_index(drop=True)
    b = ga_designs[list(PARAMETERS)].drop_duplicates().reset_index(drop=True)
    ba, bb = discrete.bins(a, space), discrete.bins(b, space)
    rows, dist = [], []
    for p in PARAMETERS:
        pa = np.array([(ba[p] == k).mean() if len(ba) else np.nan for k in range(1, 6)])
        pb = np.array([(bb[p] == k).mean() if len(bb) else np.nan for k in range(1, 6)])
        for k in range(5):
            rows.append({"parameter": p, "interval": k + 1, "doe_share": pa[k], "ga_share": pb[k]})
        dist.append({"parameter": p, "tv_distance": 0.5 * float(np.abs(pa - pb).sum()),
                     "doe_mode": int(np.argmax(pa)) + 1 if len(ba) else None,
                     "ga_mode": int(np.argmax(pb)) + 1 if len(bb) else None})
    corr = []
    for x, y in RULE_PAIRS:
        ra, pa_ = spearmanr(a[x], a[y]) if len(a) > 2 else (math.nan, math.nan)
        rb, pb_ = spearmanr(b[x], b[y]) if len(b) > 2 else (math.nan, math.nan)
        corr.append({"pair": f"{x}-{y}", "rho_doe": float(ra), "p_doe": float(pa_), "rho_ga": float(rb),
                     "p_ga": float(pb_), "doe_significant": bool(pa_ < alpha),
                     "same_sign": bool(np.sign(ra) == np.sign(rb))})
    return {"bins": pd.DataFrame(rows), "distance": pd.DataFrame(dist), "correlations": pd.DataFrame(corr),
            "n": pd.DataFrame({"set": ["doe", "ga"], "n_designs": [len(a), len(b)]})}

