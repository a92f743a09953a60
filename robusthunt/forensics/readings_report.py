"""The readings report: each reading of an open convention, its Table 3 error and its counts.

Computes :func:`robusthunt.forensics.readings.readings_table` for the default model as its files
are now, with the readings of ``data/readings.toml`` on the first ``[sample] n_designs`` designs of
the paper-size search's stream, and writes ``data/generated/physical/readings_report.json``
(keyed by every value it depends on: the model's vehicle, rule, index settings and Table 1, the
single-index conditions, the published Table 3, the readings file's values, the designs and the
solver; never file bytes).  The manuscript's table ``tab:readings`` is made from it
(:mod:`robusthunt.paper.readings_tables`).

Command line (:mod:`robusthunt.cli.readings`; every command line lives in ``robusthunt.cli``)::

    python -m robusthunt.cli.readings              # compute and write the report
    python -m robusthunt.cli.readings --designs 50 # a trial on 50 designs, not written

Progress goes to stderr, the table to stdout.
"""
from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .. import paths
from ..analysis import table3
from ..analysis.thresholds import load_conditions
from ..key import artefact_key
from ..model import eigen
from ..model.setup import Setup, resolve
from ..store import jsonable, write_text_atomic
from . import readings as rd

REPORT = paths.generated(paths.DEFAULT_MODEL) / "readings_report.json"


def report_key(setup: Setup, spec: rd.ReadingsSpec, designs: np.ndarray, published: pd.DataFrame,
               solver: str = eigen.DEFAULT_SOLVER) -> str:
    """Key of the report: every value it depends on.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model (vehicle, rule, index settings, Table 1).
    spec : robusthunt.forensics.readings.ReadingsSpec
        The readings file's values.
    designs : np.ndarray
        The common design sample, paper units.
    published : pd.DataFrame
        The published Table 3.
    solver : str, default eigen.DEFAULT_SOLVER
        The kernels' eigenvalue solver.

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    return artefact_key("readings", {
        "vehicle": setup.vehicle, "rule": setup.rule, "settings": setup.settings,
        "thresholds": setup.thresholds.as_dict(), "conditions": load_conditions(), "spec": spec,
        "designs": np.asarray(designs, float), "published": published.to_dict(orient="list"), "solver": solver})


def build(setup: Setup | None = None, spec: rd.ReadingsSpec | None = None, designs: np.ndarray | None = None,
          solver: str = eigen.DEFAULT_SOLVER, progress=None) -> dict:
    """Compute the report (module docstring).

    Parameters
    ----------
    setup : robusthunt.models.Setup | None, default None
        The model; ``None`` for the default model read from its files now.
    spec : robusthunt.forensics.readings.ReadingsSpec | None, default None
        The readings; ``None`` for ``data/readings.toml``.
    designs : np.ndarray | None, default None
        The design sample; ``None`` for the first ``spec.n_designs`` of the paper-size search's stream.
    solver : str, default eigen.DEFAULT_SOLVER
        The kernels' eigenvalue solver.
    progress : callable, optional
        Called with one line per reading.

    Returns
    -------
    dict
        ``key``, ``model``, ``n_designs``, ``solver``, ``readings`` (each reading's definition),
        ``rows`` (the table, one dict per reading), ``sets`` (each reading's indices of s1–s6) and
        ``seconds``.
    """
    setup = resolve(setup)
    spec = spec or rd.load_readings(setup=setup)
    designs = rd.sample_designs(spec.n_designs) if designs is None else np.asarray(designs, float)
    published = table3.load_published()
    t0 = time.perf_counter()
    table, sets = rd.readings_table(setup, spec, designs, published, solver, progress)
    rows = [{"reading": name, **row} for name, row in table.to_dict(orient="index").items()]
    report = {"key": report_key(setup, spec, designs, published, solver), "model": setup.name,
              "rule": dataclasses.asdict(setup.rule), "settings": dataclasses.asdict(setup.settings),
              "n_designs": int(len(designs)), "solver": solver,
              "eigenvalue_weight": spec.eigenvalue_weight,
              "readings": [{"name": r.name, "label": r.label, "reason": r.reason, "rule": dict(r.rule),
                            "settings": dict(r.settings), "std_lambda": r.std_lambda,
                            "perturbation": r.perturbation} for r in spec.readings],
              "rows": rows, "sets": {k: v.to_dict(orient="index") for k, v in sets.items()},
              "seconds": round(time.perf_counter() - t0, 1)}
    return jsonable(report, nonfinite_as_none=True)


def write(report: dict, path: Path | None = None) -> Path:
    """Write the report as JSON.

    Parameters
    ----------
    report : dict
        :func:`build`'s result.
    path : Path | None, default None
        ``None`` for :data:`REPORT`.

    Returns
    -------
    Path
        The file written.
    """
    path = Path(path) if path is not None else REPORT
    head = {"generated_by": "robusthunt.forensics.readings_report (do not edit by hand)"}
    write_text_atomic(path, json.dumps({**head, **report}, indent=1, sort_keys=True) + "\n")
    return path


def run(n_designs: int | None = None, out: Path | None = None, progress=None,
        readings: Path | None = None) -> dict:
    """Build the report and write it (the command line's work); ``n_designs`` for a trial, not written.

    Parameters
    ----------
    n_designs : int | None, default None
        A trial on the first ``n_designs`` designs of the sample (not written); ``None`` for the
        readings file's ``[sample] n_designs``, written.
    out : Path | None, default None
        The report file; ``None`` for :data:`REPORT`.
    progress : callable, optional
        Called with one line per step (e.g. printing to stderr).
    readings : Path | None, default None
        The readings file; ``None`` for ``data/readings.toml``.

    Returns
    -------
    dict
        The report.
    """
    progress = progress or (lambda line: None)
    spec = rd.load_readings(readings)
    designs = None if n_designs is None else rd.sample_designs(n_designs)
    progress(f"readings report: {len(spec.readings)} readings on "
             f"{spec.n_designs if designs is None else len(designs)} designs")
    report = build(spec=spec, designs=designs, progress=progress)
    if designs is None:
        progress(f"written {write(report, out)} (key {report['key']}, {report['seconds']} s)")
    return report


def table_text(report: dict) -> str:
    """The report's rows as plain text (the command line's output).

    Parameters
    ----------
    report : dict
        The report.

    Returns
    -------
    str
        One line per reading.
    """
    return pd.DataFrame(report["rows"]).set_index("reading").to_string()
