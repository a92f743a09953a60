"""The conventions the paper leaves open, each read several ways: one table of what each reading gives.

Each reading of ``data/readings.toml`` (:func:`load_readings`) changes one convention of a model
(:class:`robusthunt.models.Setup`): a hunting-rule value, an index setting, std(ζ_λ) over the
tracked branch instead of the envelope (:mod:`robusthunt.analysis.tracking`), or std(ζ_par) with
normal instead of uniform factors (:func:`normal_factors`).  For each, :func:`readings_table`
reports

* the mean absolute difference from the published Table 3 of each index over s1–s6
  (:func:`robusthunt.analysis.table3.compare`, :func:`~robusthunt.analysis.table3.mae`);
* how many of s1–s6 pass all of Table 1;
* on one common design sample (the first ``n_designs`` of the paper-size search's stream), the
  sequential filter of Fig. 2 (:func:`robusthunt.search.doe.filter_designs`): the designs that pass
  Table 1, the counts of the First, Second and Third single-index conditions
  (:func:`robusthunt.search.discrete.condition_results`, as the manuscript's counts are made), and
  the designs whose verdict (the stage they fail at) differs from the first reading's.

The table reports; it chooses nothing (the model's values and their reasons are its own files').
"""
from __future__ import annotations

import dataclasses
import math
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import table3, tracking
from ..analysis.indices import Evaluator
from ..analysis.thresholds import load_conditions
from ..datafiles import DataFileError
from ..model import eigen, modes
from ..model.index_settings import IndexSettings, IndexSettingsError
from ..model.setup import Setup
from ..names import INDEX_NAMES
from ..search import discrete, doe
from ..search.searchsetup import make_setup

#: the readings file
SPEC = paths.DATA / "readings.toml"
#: std(ζ_λ) over the rule's envelope (the model's) or over the tracked branch
STD_LAMBDA = ("envelope", "tracked")
#: the distribution of std(ζ_par)'s factors: the model's uniform, or normal of the same variance
PERTURBATION = ("uniform", "normal")
#: the keys a [[reading]] may have
READING_KEYS = ("name", "label", "reason", "rule", "settings", "std_lambda", "perturbation")
#: the counts' column names, in the order of the single-index conditions
COUNT_COLUMNS = ("first", "second", "third")


@dataclasses.dataclass(frozen=True)
class Reading:
    """One reading of a convention (a ``[[reading]]`` of ``data/readings.toml``).

    Parameters
    ----------
    name : str
        Row id.
    label : str
        The table's words.
    reason : str
        Why the reading is plausible.
    rule : tuple of (str, float)
        :class:`robusthunt.model.modes.HuntingRule` fields replaced.
    settings : tuple of (str, int or float)
        :class:`robusthunt.model.index_settings.IndexSettings` fields replaced.
    std_lambda : str, default "envelope"
        One of :data:`STD_LAMBDA`.
    perturbation : str, default "uniform"
        One of :data:`PERTURBATION`.
    """

    name: str
    label: str
    reason: str
    rule: tuple = ()
    settings: tuple = ()
    std_lambda: str = "envelope"
    perturbation: str = "uniform"

    def apply(self, setup: Setup) -> Setup:
        """The model with this reading's rule and settings values.

        Parameters
        ----------
        setup : robusthunt.models.Setup
            The model.

        Returns
        -------
        robusthunt.models.Setup
            The model with the replaced values (validated by the rule and the settings).
        """
        return setup.replace(rule=dataclasses.replace(setup.rule, **dict(self.rule)),
                             settings=setup.settings.replace(**dict(self.settings)))


@dataclasses.dataclass(frozen=True)
class ReadingsSpec:
    """The readings file: the common sample's size, the tracking weight, the readings.

    Parameters
    ----------
    n_designs : int
        The first ``n_designs`` designs of the paper-size search's stream.
    eigenvalue_weight : float
        ``w`` of the tracked branch's cost (:mod:`robusthunt.analysis.tracking`).
    readings : tuple of Reading
        The rows, in order.
    """

    n_designs: int
    eigenvalue_weight: float
    readings: tuple[Reading, ...]


def _table(path, where: str, value) -> tuple:
    if not isinstance(value, Mapping):
        raise DataFileError(path, where, f"must be a table {{field = value}}, got {value!r}")
    return tuple(sorted(value.items()))


def _required(path, data: Mapping, table: str, field: str):
    sub = data.get(table)
    if not isinstance(sub, Mapping) or field not in sub:
        raise DataFileError(path, f"{table}.{field}", "missing")
    return sub[field]


def load_readings(path: str | Path | None = None, setup: Setup | None = None) -> ReadingsSpec:
    """Read and check ``data/readings.toml``.

    Every reading is applied to ``setup`` (default: the default model) so that a value its rule or
    settings refuse is reported here, naming the file and the field.

    Parameters
    ----------
    path : str | Path | None, default None
        The file; ``None`` for :data:`SPEC`.
    setup : robusthunt.models.Setup | None, default None
        The model the readings are checked against; ``None`` for the default model.

    Returns
    -------
    ReadingsSpec
        The readings; :class:`robusthunt.datafiles.DataFileError` naming the file and field otherwise.
    """
    from ..model.setup import resolve
    path = Path(path) if path is not None else SPEC
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise DataFileError(path, None, f"cannot read: {exc}") from None
    n, w = (_required(path, data, table, field) for table, field in (("sample", "n_designs"),
                                                                       ("tracking", "eigenvalue_weight")))
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise DataFileError(path, "sample.n_designs", f"must be a positive integer, got {n!r}")
    if isinstance(w, bool) or not isinstance(w, (int, float)) or not math.isfinite(w) or w < 0:
        raise DataFileError(path, "tracking.eigenvalue_weight", f"must be a finite number >= 0, got {w!r}")
    raw = data.get("reading")
    if not isinstance(raw, list) or not raw:
        raise DataFileError(path, "reading", "no [[reading]] tables")
    setup = resolve(setup)
    rule_fields = {f.name for f in dataclasses.fields(modes.HuntingRule)}
    settings_fields = {f.name for f in dataclasses.fields(IndexSettings)}
    out, names = [], set()
    for i, r in enumerate(raw):
        where = f"reading[{i}]"
        unknown = [k for k in r if k not in READING_KEYS]
        if unknown:
            raise DataFileError(path, f"{where}.{unknown[0]}", f"unknown key; known: {', '.join(READING_KEYS)}")
        for key in ("name", "label", "reason"):
            if not isinstance(r.get(key), str) or not r[key].strip():
                raise DataFileError(path, f"{where}.{key}", "missing or empty")
        if r["name"] in names:
            raise DataFileError(path, f"{where}.name", f"{r['name']!r} given twice")
        names.add(r["name"])
        rule, settings = _table(path, f"{where}.rule", r.get("rule", {})), _table(path, f"{where}.settings",
                                                                                   r.get("settings", {}))
        for field, given, known in (("rule", rule, rule_fields), ("settings", settings, settings_fields)):
            for k, _ in given:
                if k not in known:
                    raise DataFileError(path, f"{where}.{field}.{k}",
                                        f"unknown field; known: {', '.join(sorted(known))}")
        for key, allowed in (("std_lambda", STD_LAMBDA), ("perturbation", PERTURBATION)):
            if key in r and r[key] not in allowed:
                raise DataFileError(path, f"{where}.{key}", f"must be one of {', '.join(allowed)}, got {r[key]!r}")
        changes = sum(bool(x) for x in (rule, settings, r.get("std_lambda", "envelope") != "envelope",
                                         r.get("perturbation", "uniform") != "uniform"))
        if changes > 1:
            raise DataFileError(path, where, "changes more than one convention")
        reading = Reading(r["name"], r["label"], r["reason"], rule, settings, r.get("std_lambda", "envelope"),
                          r.get("perturbation", "uniform"))
        try:
            reading.apply(setup)
        except (modes.HuntingRuleError, IndexSettingsError, TypeError) as exc:
            field = f"{where}.{'rule' if rule else 'settings'}"
            raise DataFileError(path, field, str(exc)) from None
        out.append(reading)
    return ReadingsSpec(int(n), float(w), tuple(out))


def normal_factors(settings: IndexSettings) -> np.ndarray:
    """std(ζ_par)'s factors drawn from a normal of the uniform's mean and variance.

    ``1 + r/sqrt(3) · N(0, 1)``: the same mean (1) and variance (r²/3) as U(1 − r, 1 + r), from the
    same seed, shape (n_par, 6).  A factor can be below 0 only beyond 1/(r/√3) ≈ 8.7 standard
    deviations (r = 0.2): never in 6,000 draws.

    Parameters
    ----------
    settings : IndexSettings
        The model's settings (``n_par``, ``relative_range``, ``seed``).

    Returns
    -------
    np.ndarray
        Shape (n_par, 6), dimensionless.
    """
    rng = np.random.default_rng(settings.seed)
    return 1.0 + settings.relative_range / math.sqrt(3.0) * rng.standard_normal(size=(settings.n_par, 6))


@dataclasses.dataclass
class ReadingEvaluator(Evaluator):
    """An :class:`~robusthunt.analysis.indices.Evaluator` with a reading's std(ζ_λ) and std(ζ_par).

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model with the reading's rule and settings (:meth:`Reading.apply`).
    solver : str, default eigen.DEFAULT_SOLVER
        The kernels' eigenvalue solver.
    std_lambda_method : str, default "envelope"
        One of :data:`STD_LAMBDA`.
    perturbation : str, default "uniform"
        One of :data:`PERTURBATION`.
    eigenvalue_weight : float, default 1.0
        The tracked branch's ``w``.
    par_cache : dict | None, default None
        std(ζ_par) results shared between evaluators (:meth:`std_par`); ``None`` for no sharing.
    """

    std_lambda_method: str = "envelope"
    perturbation: str = "uniform"
    eigenvalue_weight: float = 1.0
    par_cache: dict | None = dataclasses.field(default=None, repr=False, compare=False)
    #: the smallest MAC along each design's branch of the last tracked :meth:`std_lambda` call
    mac_min: np.ndarray | None = dataclasses.field(default=None, init=False, repr=False)

    def __post_init__(self):
        super().__post_init__()
        if self.perturbation == "normal":
            self._factors = normal_factors(self.settings)

    def std_par(self, designs, reject_above: float = math.inf) -> tuple[np.ndarray, np.ndarray]:
        """std(ζ_par) and the perturbed designs evaluated, shared between readings.

        As :meth:`robusthunt.analysis.indices.Evaluator.std_par`.

        The value of a design depends only on the design, the rule, the perturbation factors, the
        condition, the solver and ``reject_above``, never on the batch it is computed in; with a
        ``par_cache``, readings that agree in all of these (e.g. the envelope and the tracked branch)
        compute each design once.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.
        reject_above : float, default math.inf
            Early-stop bound on the std.

        Returns
        -------
        std : np.ndarray
            std(ζ_par), shape (n,) (a lower bound where stopped early).
        n_used : np.ndarray
            Perturbed designs evaluated, shape (n,).
        """
        if self.par_cache is None:
            return super().std_par(designs, reject_above)
        d = np.atleast_2d(np.asarray(designs, float))
        st = self.settings
        key = (self.rule, st.n_par, st.relative_range, st.seed, st.ddof_par, self.perturbation,
               self.thresholds["std_par"], self.solver, float(reject_above))
        store = self.par_cache.setdefault(key, {})
        rows = [r.tobytes() for r in d]
        todo = [i for i, r in enumerate(rows) if r not in store]
        if todo:
            v, n = super().std_par(d[todo], reject_above)
            store.update({rows[i]: (float(a), int(b)) for i, a, b in zip(todo, v, n)})
        got = [store[r] for r in rows]
        return np.array([g[0] for g in got], float), np.array([g[1] for g in got], np.int64)

    def std_lambda(self, designs) -> np.ndarray:
        """std(ζ_λ) of each design: the envelope's (the model's) or the tracked branch's.

        Parameters
        ----------
        designs : array_like, shape (n, 6)
            Designs in the paper's units.

        Returns
        -------
        np.ndarray
            Shape (n,), NaN where a ζ is NaN.
        """
        if self.std_lambda_method == "envelope":
            return super().std_lambda(designs)
        cond = self.thresholds["std_lambda"]
        z, self.mac_min = tracking.tracked_zeta(self.parts, self.rule, designs, cond.speed_kmh,
                                                self.settings.conicities(), self.thresholds["zeta_norm"].conicity,
                                                self.eigenvalue_weight, self.basis)
        return np.std(z, axis=1, ddof=self.settings.ddof_lambda)


def reading_evaluator(setup: Setup, reading: Reading, eigenvalue_weight: float,
                      solver: str = eigen.DEFAULT_SOLVER, par_cache: dict | None = None) -> ReadingEvaluator:
    """The evaluator of one reading of the model ``setup``.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model (the reading is applied to it).
    reading : Reading
        The reading.
    eigenvalue_weight : float
        The tracked branch's ``w``.
    solver : str, default eigen.DEFAULT_SOLVER
        The kernels' eigenvalue solver.
    par_cache : dict | None, default None
        std(ζ_par) results shared with other readings' evaluators (:meth:`ReadingEvaluator.std_par`).

    Returns
    -------
    ReadingEvaluator
        The evaluator.
    """
    return ReadingEvaluator(reading.apply(setup), solver, reading.std_lambda, reading.perturbation,
                            float(eigenvalue_weight), par_cache)


def sample_designs(n: int) -> np.ndarray:
    """The first ``n`` designs of the paper-size search's design stream (seed and method of the paper search).

    Parameters
    ----------
    n : int
        Number of designs.

    Returns
    -------
    np.ndarray
        Shape (n, 6), paper units.
    """
    return make_setup(n_sets=n).designs()


def _evaluate(ev: ReadingEvaluator, designs: np.ndarray, published: pd.DataFrame) -> dict:
    sets = table3.designs(published)
    ours = pd.DataFrame({name: ev.compute(name, sets) for name in INDEX_NAMES},
                        index=[str(s) for s in published["set"]])
    mae = table3.mae(table3.compare(ours, published))
    search = make_setup(n_sets=max(len(designs), 1), setup=ev.setup, solver=ev.solver)
    df = doe.filter_designs(designs, search, evaluator=ev)
    counts = discrete.condition_results(df, load_conditions())
    mac = ev.mac_min if ev.std_lambda_method == "tracked" else None
    q = np.nanpercentile(mac, [5, 50]) if mac is not None and np.isfinite(mac).any() else (math.nan, math.nan)
    return {"tracking_mac": [float(x) for x in q],
            "sets": ours, "mae": mae, "sets_passing": int(np.sum(ev.thresholds.passes_all(ours.to_numpy(float)))),
            "passed": int(df["passed"].sum()), "counts": counts["count"].astype(int).tolist(),
            "failed_at": df["failed_at"].astype(str).to_numpy()}


def readings_table(setup: Setup, spec: ReadingsSpec, designs: np.ndarray, published: pd.DataFrame | None = None,
                   solver: str = eigen.DEFAULT_SOLVER, progress: Callable[[str], None] | None = None
                   ) -> tuple[pd.DataFrame, dict[str, pd.DataFrame]]:
    """The readings table (module docstring): one row per reading.

    Readings that give the same evaluator (the same rule, settings and methods, e.g. a wheelset
    threshold equal to the model's) are computed once, and a design's std(ζ_par) once for all
    readings that compute it alike (:meth:`ReadingEvaluator.std_par`).

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model every reading is applied to.
    spec : ReadingsSpec
        The readings (:func:`load_readings`).
    designs : np.ndarray
        The common design sample, shape (n, 6), paper units.
    published : pd.DataFrame | None, default None
        The published Table 3; ``None`` to read it.
    solver : str, default eigen.DEFAULT_SOLVER
        The kernels' eigenvalue solver.
    progress : callable, optional
        Called with one line per reading (e.g. printing to stderr).

    Returns
    -------
    table : pandas.DataFrame
        Index: reading name; columns ``label``, ``mae_<index>`` for the four indices [-],
        ``sets_passing`` (of s1–s6), ``passed`` (designs of the sample passing Table 1),
        :data:`COUNT_COLUMNS` (First/Second/Third condition counts) and ``verdicts_changed``
        (designs whose stage of failure differs from the first reading's); ``tracking_mac_q05`` and
        ``tracking_mac_median``: for a tracked reading the 5 % and 50 % quantiles of the smallest MAC along
        each branch over the designs of the sample that reach std(ζ_λ) (NaN for the others).
    sets : dict
        Reading name → its four indices of s1–s6 (index: set).
    """
    published = published if published is not None else table3.load_published()
    designs = np.asarray(designs, float)
    done: dict[tuple, dict] = {}
    par_cache: dict = {}
    rows, sets = [], {}
    first = None
    for k, r in enumerate(spec.readings):
        ev_key = (r.apply(setup), r.std_lambda, r.perturbation)
        if ev_key not in done:
            ev = reading_evaluator(setup, r, spec.eigenvalue_weight, solver, par_cache)
            done[ev_key] = _evaluate(ev, designs, published)
        res = done[ev_key]
        first = res if first is None else first
        row = {"reading": r.name, "label": r.label, **{f"mae_{i}": float(res["mae"][i]) for i in INDEX_NAMES},
               "sets_passing": res["sets_passing"], "passed": res["passed"],
               **dict(zip(COUNT_COLUMNS, res["counts"])),
               "verdicts_changed": int(np.sum(res["failed_at"] != first["failed_at"]))}
        row["tracking_mac_q05"], row["tracking_mac_median"] = res["tracking_mac"]
        rows.append(row)
        sets[r.name] = res["sets"]
        if progress is not None:
            progress(f"reading {k + 1}/{len(spec.readings)} {r.name}: passed {row['passed']}, counts "
                     f"{row['first']}/{row['second']}/{row['third']}, sets {row['sets_passing']}")
    return pd.DataFrame(rows).set_index("reading"), sets
