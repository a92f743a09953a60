"""Hunting ζ, critical speeds, root loci over speed and conicity, ζ maps (Sections 2.2, 4).

Public functions take speeds in km/h and designs in the paper's units (an (n, 6) or (6,)
array, columns kpx, kpy [kN/mm], csx, csy [kN·s/m], kncsx, kncsy [kN/mm]); everything is
converted to SI once, here, through :mod:`robusthunt.model.units`.  Every function takes the
model as the keyword ``setup`` (a :class:`robusthunt.model.setup.Setup`; default ``None``, the
default model, :func:`robusthunt.model.setup.resolve`).
"""
from __future__ import annotations

import math
from typing import Callable

import numpy as np
import pandas as pd
import scipy.optimize

from . import batch_kernels, eigen, elements, kernels, modes, statespace, units
from .car import GROUPS
from .creep import creep_matrices
from .elements import spring
from .setup import Setup, resolve


def as_designs(designs) -> tuple[np.ndarray, bool]:
    """Designs as an (n, 6) float array in the paper's units, and whether one was given.

    Parameters
    ----------
    designs : array_like, shape (n, 6) or (6,)
        Designs in the paper's units (module docstring); every value positive and finite.

    Returns
    -------
    designs : np.ndarray
        Shape (n, 6), float, paper units.
    single : bool
        Whether one design (shape (6,)) was given.
    """
    d = np.asarray(designs, dtype=float)
    single = d.ndim == 1
    d = np.atleast_2d(d)
    if d.ndim != 2 or d.shape[1] != 6:
        raise ValueError(f"designs must have shape (n, 6) or (6,) with columns {units.DESIGN_COLUMNS}, got {np.shape(designs)}")
    if not np.all(np.isfinite(d)) or np.any(d <= 0):
        bad = np.argwhere(~(np.isfinite(d) & (d > 0)))[0]
        raise ValueError(f"design row {bad[0]}: '{units.DESIGN_COLUMNS[bad[1]]}' must be positive and finite, got {d[tuple(bad)]}")
    return d, single


def kernel_inputs(parts: statespace.SystemParts, rule: modes.HuntingRule):
    """(mass, groups, rel, f_min, f_max, min_share, max_frame, max_frel) as the kernels take them.

    Parameters
    ----------
    parts : statespace.SystemParts
        The design-independent parts of the vehicle.
    rule : modes.HuntingRule
        The hunting-mode rule.

    Returns
    -------
    tuple
        ``(mass [kg, kg m²], groups (int64), rel (the rigid-bogie map), f_min [Hz], f_max [Hz], min_share,
        max_frame, max_frel)``, the shared arguments of :mod:`robusthunt.model.kernels`.
    """
    return (parts.model.mass, modes.group_index(parts.model).astype(np.int64), modes.rigid_bogie_map(parts.model),
            *rule.as_row())


def hunting_zeta(designs, speed_kmh: float, conicity: float, *, setup: Setup | None = None,
                 return_frequency: bool = False, solver: str = eigen.DEFAULT_SOLVER):
    """Stability index ζ of the hunting mode (Section 2.2) for each design.

    Parameters
    ----------
    designs : array_like, shape (n, 6) or (6,)
        Designs in the paper's units (see module docstring).
    speed_kmh : float
        Running speed, km/h.
    conicity : float
        Equivalent conicity λ, dimensionless.
    setup : Setup | None, default None
        The model (vehicle and hunting rule); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).
    return_frequency : bool, default False
        Also return the hunting frequency, Hz.
    solver : str, default eigen.DEFAULT_SOLVER
        Eigenvalue solver, one of :data:`robusthunt.model.eigen.SOLVERS`.

    Returns
    -------
    zeta : float or numpy.ndarray
        ζ, shape (n,) (a float for a single design); NaN where no mode fits the rule. Computed by the numba
        kernel (:func:`hunting_zeta_reference` is the plain path).
    freq_hz : float or numpy.ndarray
        Only with ``return_frequency``: the hunting frequency, Hz, same shape.

    Examples
    --------
    Set s1 of Table 3 at the ζ_norm condition of Table 1, default model and another one:

    >>> import robusthunt as rh
    >>> s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    >>> z, f = rh.hunting_zeta(s1, 350, 0.17, return_frequency=True)
    >>> round(z, 3), round(f, 2)
    (-0.232, 4.85)
    >>> round(rh.hunting_zeta(s1, 350, 0.17, setup=rh.load("handbook")), 3)
    -0.3
    """
    setup = resolve(setup)
    d, single = as_designs(designs)
    parts = statespace.system_parts(setup.vehicle)
    basis = statespace.affine_basis(parts, float(units.kmh_to_ms(speed_kmh)), float(conicity))
    theta = statespace.design_coefficients(units.design_to_si(d))
    z, f = batch_kernels.hunting_zeta_batch(basis, theta, *kernel_inputs(parts, setup.rule), eigen.solver_code(solver))
    if single:
        z, f = float(z[0]), float(f[0])
    return (z, f) if return_frequency else z


def hunting_zeta_reference(designs, speed_kmh: float, conicity: float, *, setup: Setup | None = None) -> np.ndarray:
    """Plain numpy/scipy path of :func:`hunting_zeta`: assemble A directly, ``scipy.linalg.eig``
    with eigenvectors, energy shares of every mode, the rule.  Used to test the kernel.

    Parameters
    ----------
    designs : array_like, shape (n, 6) or (6,)
        Designs in the paper's units.
    speed_kmh : float
        Running speed, km/h.
    conicity : float
        Equivalent conicity λ.
    setup : Setup | None, default None
        The model (vehicle and hunting rule); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).

    Returns
    -------
    np.ndarray
        ζ of the hunting mode, shape (n,); NaN where no mode fits the rule.
    """
    setup = resolve(setup)
    d, _ = as_designs(designs)
    parts = statespace.system_parts(setup.vehicle)
    out = np.empty(len(d))
    for i, row in enumerate(units.design_to_si(d)):
        A = statespace.state_matrix_for(parts, row, float(units.kmh_to_ms(speed_kmh)), float(conicity))
        m = modes.modes(A, parts.model, setup.rule)
        out[i] = m.zeta[m.hunting] if m.hunting >= 0 else np.nan
    return out


def max_zeta(design, speed_kmh: float, conicity: float, *, setup: Setup | None = None) -> float:
    """Largest ζ over all modes (any mode, not only hunting) of one design.

    Parameters
    ----------
    design : array_like, shape (6,)
        One design in the paper's units.
    speed_kmh : float
        Running speed, km/h.
    conicity : float
        Equivalent conicity λ.
    setup : Setup | None, default None
        The model (its vehicle); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).

    Returns
    -------
    float
        The largest ζ = ``Re(s)/|s|`` over all eigenvalues of A.
    """
    d, _ = as_designs(design)
    parts = statespace.system_parts(resolve(setup).vehicle)
    A = statespace.state_matrix_for(parts, units.design_to_si(d[0]), float(units.kmh_to_ms(speed_kmh)), float(conicity))
    return float(kernels.max_zeta_from_matrix(A))


def first_crossing(fun: Callable[[float], float], grid: np.ndarray, xtol: float) -> float:
    """Lowest x in ``grid`` range where ``fun`` goes from < 0 to >= 0 (bracket + Brent).

    A NaN value (no mode fits the hunting rule, e.g. at very low speed where the
    wheelset motion is not oscillatory) counts as stable.  Returns ``inf`` if ``fun``
    stays negative on the whole grid and NaN if it is already >= 0 at the first point.

    Parameters
    ----------
    fun : Callable[[float], float]
        Function of x (e.g. ζ as a function of speed), negative where stable.
    grid : np.ndarray
        Increasing points of x that bracket the crossing.
    xtol : float
        Absolute tolerance of Brent's method, units of x.

    Returns
    -------
    float
        The crossing, units of x; ``inf`` if none on the grid, NaN if ``fun`` is not negative at
        ``grid[0]``.
    """
    def f(x):
        val = fun(x)
        return -1.0 if math.isnan(val) else val

    prev_x = grid[0]
    if not f(prev_x) < 0:
        return math.nan
    for x in grid[1:]:
        if not f(x) < 0:
            return float(scipy.optimize.brentq(f, prev_x, x, xtol=xtol))
        prev_x = x
    return math.inf


def critical_speed(designs, conicity: float, *, setup: Setup | None = None, mode: str = "hunting",
                   v_min_kmh: float = 20.0, v_max_kmh: float = 800.0, step_kmh: float = 10.0,
                   xtol_kmh: float = 0.01):
    """Linear critical speed [km/h]: the lowest speed at which ζ becomes >= 0.

    ``mode="hunting"`` follows the hunting mode of the rule; ``mode="any"`` the largest ζ
    over all modes.  Speeds are scanned from ``v_min_kmh`` to ``v_max_kmh`` in steps of
    ``step_kmh`` to bracket the first crossing, which Brent's method then locates to
    ``xtol_kmh``.  Returns ``inf`` when stable up to ``v_max_kmh`` and NaN when already
    unstable at ``v_min_kmh``.  An instability confined between two scan points closer
    than ``step_kmh`` can be missed: lower ``step_kmh`` to be sure.

    Parameters
    ----------
    designs : array_like, shape (n, 6) or (6,)
        Designs in the paper's units.
    conicity : float
        Equivalent conicity λ.
    setup : Setup | None, default None
        The model (its vehicle); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).
    mode : str, default 'hunting'
        ``"hunting"`` (the rule's hunting mode) or ``"any"`` (largest ζ over all modes).
    v_min_kmh : float, default 20.0
        Lowest speed of the scan, km/h.
    v_max_kmh : float, default 800.0
        Highest speed of the scan, km/h.
    step_kmh : float, default 10.0
        Step of the bracketing scan, km/h.
    xtol_kmh : float, default 0.01
        Tolerance of the located speed, km/h.

    Returns
    -------
    float or np.ndarray
        Critical speed, km/h, shape (n,) (a float for one design); ``inf`` if stable up to ``v_max_kmh``,
        NaN if unstable at ``v_min_kmh``.

    Examples
    --------
    >>> import robusthunt as rh
    >>> s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    >>> round(rh.critical_speed(s1, 0.30), 1)
    447.5
    """
    if mode not in ("hunting", "any"):
        raise ValueError(f"mode must be 'hunting' or 'any', got {mode!r}")
    if not 0 < v_min_kmh < v_max_kmh:
        raise ValueError(f"need 0 < v_min_kmh < v_max_kmh, got {v_min_kmh}, {v_max_kmh}")
    setup = resolve(setup)
    d, single = as_designs(designs)
    grid = np.arange(v_min_kmh, v_max_kmh + 0.5 * step_kmh, step_kmh)
    grid[-1] = min(grid[-1], v_max_kmh)
    out = np.empty(len(d))
    for i, row in enumerate(d):
        if mode == "hunting":
            fun = lambda v, row=row: float(hunting_zeta(row, v, conicity, setup=setup))
        else:
            fun = lambda v, row=row: max_zeta(row, v, conicity, setup=setup)
        out[i] = first_crossing(fun, grid, xtol_kmh)
    return float(out[0]) if single else out


def track_modes(s_steps: list[np.ndarray]) -> np.ndarray:
    """Order eigenvalues step by step so that column k follows one mode.

    Eigenvalues come back unordered; between consecutive steps they are matched by the
    assignment that minimises the total distance ``|s_i - s_j|`` (Hungarian algorithm).
    Returns indices (n_steps, k) into each step's array.

    Parameters
    ----------
    s_steps : list[np.ndarray]
        Eigenvalues at each step, each an array of the same length k, 1/s.

    Returns
    -------
    np.ndarray
        Shape (n_steps, k): indices into each step's array, column k following one mode.
    """
    order = [np.arange(len(s_steps[0]))]
    for prev, cur in zip(s_steps[:-1], s_steps[1:]):
        p = prev[order[-1]]
        cost = np.abs(p[:, None] - cur[None, :])
        _, col = scipy.optimize.linear_sum_assignment(cost)
        order.append(col)
    return np.array(order)


def _locus(design, points: list[tuple[float, float]], setup: Setup | None) -> pd.DataFrame:
    setup = resolve(setup)
    d, _ = as_designs(design)
    parts = statespace.system_parts(setup.vehicle)
    results = []
    for kmh, lam in points:
        A = statespace.state_matrix_for(parts, units.design_to_si(d[0]), float(units.kmh_to_ms(kmh)), float(lam))
        results.append(modes.modes(A, parts.model, setup.rule, oscillatory_only=False))
    order = track_modes([r.s for r in results])
    rows = []
    for (kmh, lam), r, idx in zip(points, results, order):
        for track, i in enumerate(idx):
            if not r.s[i].imag > modes.OSCILLATORY_TOL * abs(r.s[i]):
                continue
            rows.append({"speed_kmh": kmh, "conicity": lam, "mode": track,
                         "real": r.s[i].real, "imag": r.s[i].imag, "freq_hz": r.freq_hz[i],
                         "zeta": r.zeta[i], **{f"share_{g}": r.shares[i, j] for j, g in enumerate(GROUPS)},
                         "hunting": bool(i == r.hunting)})
    return pd.DataFrame(rows)


def root_locus_speed(design, conicity: float, speeds_kmh, *, setup: Setup | None = None) -> pd.DataFrame:
    """Oscillatory eigenvalues of one design over speed (Fig. 11), tracked across steps.

    Returns a long table: speed_kmh, conicity, mode (track id), real, imag [1/s],
    freq_hz, zeta, share_wheelset/frame/carbody, hunting (the rule's pick at that step).
    All 42 eigenvalues are tracked (so a pair that turns into two real roots keeps its
    ids); rows are kept for the oscillatory ones (imag > 0) only.

    Parameters
    ----------
    design : array_like, shape (6,)
        One design in the paper's units.
    conicity : float
        Equivalent conicity λ.
    speeds_kmh : sequence of float
        Speeds of the locus, km/h.
    setup : Setup | None, default None
        The model (vehicle and hunting rule); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).

    Returns
    -------
    pd.DataFrame
        The long table described above, one row per oscillatory eigenvalue and speed.

    Examples
    --------
    The hunting mode of set s1 at λ = 0.17 (its frequency rises and ζ grows towards 0 with speed):

    >>> from robusthunt.model import stability
    >>> s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    >>> loc = stability.root_locus_speed(s1, 0.17, [200, 300, 400])
    >>> hunt = loc[loc["hunting"]]
    >>> [(v, round(f, 2), round(z, 3)) for v, f, z in zip(hunt["speed_kmh"], hunt["freq_hz"], hunt["zeta"])]
    [(200.0, 2.68, -0.438), (300.0, 4.19, -0.307), (400.0, 5.38, -0.161)]
    """
    return _locus(design, [(float(v), float(conicity)) for v in speeds_kmh], setup)


def root_locus_conicity(design, speed_kmh: float, conicities, *, setup: Setup | None = None) -> pd.DataFrame:
    """As :func:`root_locus_speed`, over equivalent conicity at one speed (Fig. 12).

    Parameters
    ----------
    design : array_like, shape (6,)
        One design in the paper's units.
    speed_kmh : float
        Running speed, km/h.
    conicities : sequence of float
        Equivalent conicities of the locus.
    setup : Setup | None, default None
        The model (vehicle and hunting rule); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).

    Returns
    -------
    pd.DataFrame
        The long table of :func:`root_locus_speed`, one row per oscillatory eigenvalue and conicity.

    Examples
    --------
    >>> from robusthunt.model import stability
    >>> s1 = [88.4, 5.92, 4009, 43.6, 6.67, 15.4]
    >>> loc = stability.root_locus_conicity(s1, 350, [0.05, 0.17, 0.30])
    >>> hunt = loc[loc["hunting"]]
    >>> [(c, round(f, 2), round(z, 3)) for c, f, z in zip(hunt["conicity"], hunt["freq_hz"], hunt["zeta"])]
    [(0.05, 1.37, -0.358), (0.17, 4.85, -0.232), (0.3, 6.66, -0.131)]
    """
    return _locus(design, [(float(speed_kmh), float(c)) for c in conicities], setup)


def zeta_map(design, speeds_kmh, conicities, *, setup: Setup | None = None) -> np.ndarray:
    """Hunting ζ over a speed × conicity grid (Fig. 13) → (len(speeds), len(conicities)).

    Parameters
    ----------
    design : array_like, shape (6,)
        One design in the paper's units.
    speeds_kmh : sequence of float
        Speeds, km/h.
    conicities : sequence of float
        Equivalent conicities.
    setup : Setup | None, default None
        The model (vehicle and hunting rule); ``None`` for the default model (:func:`robusthunt.model.setup.resolve`).

    Returns
    -------
    np.ndarray
        Hunting ζ, shape (len(speeds_kmh), len(conicities)); NaN where no mode fits the rule.
    """
    setup = resolve(setup)
    d, _ = as_designs(design)
    parts = statespace.system_parts(setup.vehicle)
    theta = statespace.design_coefficients(units.design_to_si(d))
    out = np.empty((len(speeds_kmh), len(conicities)))
    for i, v in enumerate(speeds_kmh):
        bases = np.array([statespace.affine_basis(parts, float(units.kmh_to_ms(v)), float(c)) for c in conicities])
        out[i] = batch_kernels.hunting_zeta_multi(bases, theta, *kernel_inputs(parts, setup.rule))[0]
    return out


def wheelset_critical_speed(mass: float, yaw_inertia: float, lateral_stiffness: float, yaw_stiffness: float,
                            creep_coefficient: float, half_gauge: float, rolling_radius: float,
                            conicity: float, v_max: float = 2000.0, n_grid: int = 400) -> float:
    """Critical speed [m/s] of one wheelset elastically restrained to a fixed frame.

    The wheelset (lateral y, yaw ψ; SI inputs: kg, kg m², N/m, N m/rad, N, m, m) is
    built with the same machinery as the car — springs as elongation forms, the linear
    Kalker terms of :mod:`robusthunt.model.creep` with f11 = f22 = ``creep_coefficient`` and
    contact semi-distance ``half_gauge`` — and its critical speed is the first zero of
    the largest ζ of the eigenvalues of A, bracketed on a logarithmic grid up to
    ``v_max`` and refined by Brent's method.  ``inf`` if stable up to ``v_max``.

    Parameters
    ----------
    mass : float
        Wheelset mass, kg.
    yaw_inertia : float
        Wheelset yaw inertia, kg m².
    lateral_stiffness : float
        Lateral restraint stiffness, N/m.
    yaw_stiffness : float
        Yaw restraint stiffness, N m/rad.
    creep_coefficient : float
        Creep coefficient f11 = f22, N.
    half_gauge : float
        Contact semi-distance l0, m.
    rolling_radius : float
        Rolling radius r0, m.
    conicity : float
        Equivalent conicity λ.
    v_max : float, default 2000.0
        Highest speed searched, m/s.
    n_grid : int, default 400
        Points of the logarithmic bracketing grid from 0.1 m/s to ``v_max``.

    Returns
    -------
    float
        Critical speed, m/s; ``inf`` if stable up to ``v_max``.
    """
    ey, epsi = np.eye(2)
    elems = [spring("lateral", ey, "ky"), spring("yaw", epsi, "kpsi")]
    K_s, C_s = elements.assemble(elems, {"ky": lateral_stiffness, "kpsi": yaw_stiffness}, 2)
    M = np.array([mass, yaw_inertia])

    def fun(v: float) -> float:
        Kc, Cc = creep_matrices(2, [(0, 1)], creep_coefficient, creep_coefficient, half_gauge,
                                rolling_radius, v, conicity)
        A = statespace.state_matrix(M, K_s + Kc, C_s + Cc, np.zeros((2, 0)), np.zeros(0), np.zeros(0))
        return float(kernels.max_zeta_from_matrix(A))

    grid = np.geomspace(0.1, v_max, n_grid)
    return first_crossing(fun, grid, xtol=1e-9 * v_max)
