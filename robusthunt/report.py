"""The paper's outputs other than figures: notebook parameters, cached design searches,
``numbers.tex`` macros, LaTeX tables, and the data of the reproduction report.

* **Notebook parameters** (:data:`PARAMETERS`, :func:`check_parameters`): every notebook
  in ``notebooks/`` has a papermill ``parameters`` cell; its first cells call
  :func:`check_parameters`, which rejects unknown names, wrong types and upside-down
  ranges with a :class:`ParameterError` that says what to change.
* **Design search cache** (:func:`cached_search`): the search of Section 2.3 is stored in
  ``data/results/doe-<key>.parquet``, ``<key>`` being the hash of its configuration
  (:meth:`robusthunt.doe.SearchSetup.key`); a run whose thresholds are all inside those
  of a stored run of the same designs is answered from it.
* **Macros** (:func:`update_numbers`): each notebook stores the numbers the manuscript
  quotes as a JSON fragment ``generated/numbers-<section>.json``; ``numbers.tex`` is
  rebuilt from all fragments, one ``\\newcommand`` per number.
* **Tables** (:func:`latex_table` and the ``*_tex`` writers): Tables 1-3, Appendix Table
  1 with the assumed values, and the reproduction-report tables.
* **Verdicts** (:func:`value_verdict`, :func:`count_verdict`, :func:`rule_checks_search`,
  :func:`rule_checks_sets`): each published number or stated rule beside our number or
  statistic, the difference, and a verdict reproduced / partly / not reproduced, with the
  criterion written into the evidence text.
"""
from __future__ import annotations

import dataclasses
import difflib
import json
import math
import re
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from . import paths, units
from .thresholds import SingleIndexCondition, Thresholds, load_conditions, load_thresholds

INDEX_NAMES = ("zeta_low", "zeta_norm", "std_par", "std_lambda")
INDEX_TEX = {"zeta_low": r"$\zeta_{low}$", "zeta_norm": r"$\zeta_{norm}$",
             "std_par": r"$\mathrm{std}(\zeta_{par})$", "std_lambda": r"$\mathrm{std}(\zeta_{\lambda})$"}
PARAM_TEX = {"kpx": r"$k_{px}$", "kpy": r"$k_{py}$", "csx": r"$c_{sx}$", "csy": r"$c_{sy}$",
             "kncsx": r"$k_{ncsx}$", "kncsy": r"$k_{ncsy}$"}
UNIT_TEX = {"kN/mm": "kN/mm", "kN s/m": r"kN\,s/m"}
PAPER_N_SETS = 50_000
DEFAULT_SEED = 2023
QUICK_N_SETS = 600


# =============================================================================== parameters
class ParameterError(ValueError):
    """A bad notebook parameter; the message names it and says what is allowed."""


#: threshold parameter -> (index, bound) of Table 1
THRESHOLD_PARAMETERS = {"zeta_low_min": ("zeta_low", "min"), "zeta_low_max": ("zeta_low", "max"),
                        "zeta_norm_min": ("zeta_norm", "min"), "zeta_norm_max": ("zeta_norm", "max"),
                        "std_par_max": ("std_par", "max"), "std_lambda_max": ("std_lambda", "max")}
#: condition parameter -> (condition number, bound) of Section 3.2
CONDITION_PARAMETERS = {"cond1_zeta_low_min": (1, "min"), "cond1_zeta_low_max": (1, "max"),
                        "cond2_std_par_max": (2, "max"), "cond3_std_lambda_max": (3, "max")}

_SEARCH = {**{k: "optional_float" for k in THRESHOLD_PARAMETERS},
           "n_sets": "optional_positive_int", "quick_n_sets": "positive_int", "seed": "nonnegative_int",
           "method": "method", "results_dir": "path", "workers": "optional_positive_int", "progress": "bool"}
_COMMON = {"quick": "bool", "output_dir": "path"}
_LOCI = {"locus_conicity": "positive_float", "locus_speed_min_kmh": "positive_float",
         "locus_speed_max_kmh": "positive_float", "locus_n_speeds": "count",
         "locus_speed_kmh": "positive_float", "locus_conicity_min": "positive_float",
         "locus_conicity_max": "positive_float", "locus_n_conicities": "count",
         "map_speed_min_kmh": "positive_float", "map_speed_max_kmh": "positive_float", "map_n_speeds": "count",
         "map_conicity_min": "positive_float", "map_conicity_max": "positive_float", "map_n_conicities": "count",
         "critical_conicities": "positive_floats", "f_max_hz": "positive_float"}

#: the parameters of each notebook (name -> kind); the notebooks' ``parameters`` cells
#: hold exactly these names (tests/test_notebooks.py checks it).
PARAMETERS: dict[str, dict[str, str]] = {
    "01_vehicle_model": {**_COMMON, "nominal_design": "optional_design", "nominal_speed_kmh": "positive_float",
                         "nominal_conicity": "positive_float"},
    "02_design_process": {**_COMMON, **_SEARCH},
    "03_matching_rules": {**_COMMON, **_SEARCH, **{k: "optional_float" for k in CONDITION_PARAMETERS}},
    "04_stability_analysis": {**_COMMON, **{k: "optional_float" for k in THRESHOLD_PARAMETERS}, **_LOCI},
}


def _is_number(x) -> bool:
    return isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, bool)


def _as_bool(name: str, x) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, str) and x.strip().lower() in ("true", "false", "1", "0", "yes", "no"):
        return x.strip().lower() in ("true", "1", "yes")
    if _is_number(x) and x in (0, 1):
        return bool(x)
    raise ParameterError(f"parameter '{name}' must be True or False, got {x!r}")


def _as_int(name: str, x, lo: int) -> int:
    if _is_number(x) and float(x).is_integer():
        x = int(x)
    elif isinstance(x, str):
        try:
            x = int(x.replace("_", "").replace(",", ""))
        except ValueError:
            pass
    if not isinstance(x, int) or isinstance(x, bool) or x < lo:
        raise ParameterError(f"parameter '{name}' must be an integer >= {lo}, got {x!r}")
    return x


def _as_float(name: str, x, positive: bool = False) -> float:
    if isinstance(x, str):
        try:
            x = float(x)
        except ValueError:
            pass
    if not _is_number(x) or not math.isfinite(float(x)) or (positive and float(x) <= 0):
        raise ParameterError(f"parameter '{name}' must be a finite number{' > 0' if positive else ''}, got {x!r}")
    return float(x)


def _convert(name: str, kind: str, x):
    if kind == "bool":
        return _as_bool(name, x)
    if kind == "path":
        if x is None:
            return None
        if not isinstance(x, (str, Path)) or not str(x).strip():
            raise ParameterError(f"parameter '{name}' must be a folder path (a string) or None, got {x!r}")
        return Path(x)
    if kind == "method":
        if x not in ("random", "lhs", "sobol"):
            raise ParameterError(f"parameter '{name}' must be 'random', 'lhs' or 'sobol', got {x!r}")
        return x
    if kind.startswith("optional_") and x is None:
        return None
    base = kind.removeprefix("optional_")
    if base == "float":
        return _as_float(name, x)
    if base == "positive_float":
        return _as_float(name, x, positive=True)
    if base in ("positive_int", "count"):
        return _as_int(name, x, 2 if base == "count" else 1)
    if base == "nonnegative_int":
        return _as_int(name, x, 0)
    if base == "positive_floats":
        if isinstance(x, str):
            x = [s for s in re.split(r"[,\s]+", x.strip("[]() ")) if s]
        if not isinstance(x, (list, tuple)) or not x:
            raise ParameterError(f"parameter '{name}' must be a non-empty list of numbers > 0, got {x!r}")
        return [_as_float(f"{name}[{i}]", v, positive=True) for i, v in enumerate(x)]
    if base == "design":
        if isinstance(x, str):
            x = [s for s in re.split(r"[,\s]+", x.strip("[]() ")) if s]
        if not isinstance(x, (list, tuple)) or len(x) != 6:
            raise ParameterError(f"parameter '{name}' must be 6 numbers {units.DESIGN_COLUMNS} "
                                 f"in {units.DESIGN_UNITS}, or None, got {x!r}")
        return [_as_float(f"{name}[{c}]", v, positive=True) for c, v in zip(units.DESIGN_COLUMNS, x)]
    raise AssertionError(f"unknown parameter kind {kind!r}")  # pragma: no cover


def check_parameters(namespace: Mapping[str, Any], notebook: str, before: Iterable[str] = ()) -> dict[str, Any]:
    """Validate a notebook's parameters → dict of converted values.

    Args:
        namespace: the notebook's ``globals()`` after the parameters (and papermill's
            injected parameters) ran.
        notebook: notebook name (a key of :data:`PARAMETERS`).
        before: names defined before the parameters cell; any other new name that is not
            a parameter of this notebook was injected by mistake (a typo, or a parameter of
            another notebook) and is rejected.  Names starting with ``_`` are ignored
            (IPython's own).

    Raises :class:`ParameterError` for an unknown name, a missing parameter, a value of
    the wrong type, or a range with min > max (after the defaults of ``data/`` are
    filled in, see :func:`search_thresholds` and :func:`condition_list`).
    """
    spec = PARAMETERS[notebook]
    before = set(before)
    unknown = sorted(n for n in namespace if n not in before and n not in spec and not n.startswith("_"))
    if unknown:
        hints = []
        for n in unknown:
            close = difflib.get_close_matches(n, list(spec), n=1)
            hints.append(f"'{n}'" + (f" (did you mean '{close[0]}'?)" if close else ""))
        raise ParameterError(f"unknown parameter {', '.join(hints)} for notebook {notebook}; "
                             f"its parameters are: {', '.join(spec)}")
    missing = [n for n in spec if n not in namespace]
    if missing:
        raise ParameterError(f"notebook {notebook}: parameter {missing[0]!r} is not defined in its parameters cell")
    out = {n: _convert(n, kind, namespace[n]) for n, kind in spec.items()}
    if any(k in out for k in THRESHOLD_PARAMETERS):
        search_thresholds(out)
    if any(k in out for k in CONDITION_PARAMETERS):
        condition_list(out)
    for lo, hi in (("locus_speed_min_kmh", "locus_speed_max_kmh"), ("locus_conicity_min", "locus_conicity_max"),
                   ("map_speed_min_kmh", "map_speed_max_kmh"), ("map_conicity_min", "map_conicity_max")):
        if lo in out and out[lo] >= out[hi]:
            raise ParameterError(f"parameters '{lo}' ({out[lo]}) must be below '{hi}' ({out[hi]})")
    return out


def search_thresholds(params: Mapping[str, Any], base: Thresholds | None = None) -> Thresholds:
    """Table 1 (``data/thresholds.csv``) with the notebook's threshold parameters applied.

    A parameter left ``None`` keeps the value of ``data/``.  Raises
    :class:`ParameterError` if a resulting range has min > max.
    """
    base = base if base is not None else load_thresholds()
    ranges = {}
    for idx in INDEX_NAMES:
        lo, hi = base[idx].min, base[idx].max
        for pname, (i, bound) in THRESHOLD_PARAMETERS.items():
            if i == idx and params.get(pname) is not None:
                if bound == "min":
                    lo = float(params[pname])
                else:
                    hi = float(params[pname])
        if lo > hi:
            names = [p for p, (i, _) in THRESHOLD_PARAMETERS.items() if i == idx]
            raise ParameterError(f"threshold range of {idx} is upside down: min {lo} > max {hi} "
                                 f"(parameters {', '.join(names)}; data/thresholds.csv gives "
                                 f"[{base[idx].min}, {base[idx].max}])")
        if (lo, hi) != (base[idx].min, base[idx].max):
            ranges[idx] = (lo, hi)
    return base.override(ranges) if ranges else base


def condition_list(params: Mapping[str, Any], base: Sequence[SingleIndexCondition] | None = None) -> list[SingleIndexCondition]:
    """The Section 3.2 conditions (``data/single_index_conditions.csv``) with the
    notebook's ``cond*`` parameters applied (``None`` keeps the value of ``data/``)."""
    base = list(base) if base is not None else load_conditions()
    out = []
    for c in base:
        lo, hi = c.min, c.max
        for pname, (num, bound) in CONDITION_PARAMETERS.items():
            if num == c.number and params.get(pname) is not None:
                if bound == "min":
                    lo = float(params[pname])
                else:
                    hi = float(params[pname])
        if lo > hi:
            raise ParameterError(f"{c.name} ({c.index}) range is upside down: min {lo} > max {hi} "
                                 f"(parameters cond{c.number}_*)")
        out.append(dataclasses.replace(c, min=lo, max=hi))
    return out


def effective_n_sets(params: Mapping[str, Any]) -> int:
    """``n_sets``, or when it is None: :data:`PAPER_N_SETS` (or ``quick_n_sets`` if quick)."""
    if params.get("n_sets") is not None:
        return int(params["n_sets"])
    return int(params["quick_n_sets"]) if params.get("quick") else PAPER_N_SETS


def parameter_table(params: Mapping[str, Any]) -> pd.DataFrame:
    """The validated parameters as a two-column table (for the notebooks)."""
    return pd.DataFrame({"parameter": list(params), "value": [str(v) for v in params.values()]})


@dataclasses.dataclass(frozen=True)
class OutputFolders:
    """Where a notebook writes: ``<root>/figures``, ``<root>/tables``, ``<root>/generated``.

    ``root`` None means ``paper/``; a relative path is taken from the current directory.
    """

    root: Path

    def __init__(self, root: str | Path | None = None):
        object.__setattr__(self, "root", Path(root).resolve() if root is not None else paths.PAPER)
        for sub in (self.figures, self.tables, self.generated):
            sub.mkdir(parents=True, exist_ok=True)

    @property
    def figures(self) -> Path:
        return self.root / "figures"

    @property
    def tables(self) -> Path:
        return self.root / "tables"

    @property
    def generated(self) -> Path:
        return self.root / "generated"

    def check(self, files: Iterable[str]) -> list[Path]:
        """Raise if any expected output file (relative to ``root``) is missing or empty."""
        bad = [f for f in files if not (self.root / f).is_file() or (self.root / f).stat().st_size == 0]
        if bad:
            raise RuntimeError(f"outputs missing or empty under {self.root}: {', '.join(bad)}")
        return [self.root / f for f in files]


# =============================================================================== design search
def _stored_config(path: Path) -> dict | None:
    import pyarrow.parquet as pq
    try:
        meta = pq.read_schema(path).metadata or {}
        return json.loads(meta[b"robusthunt"])
    except Exception:  # noqa: BLE001 - an unreadable file is simply not a candidate
        return None


def _contains(wide: Sequence, narrow: Sequence) -> bool:
    """Whether threshold [min, max] ``narrow`` lies inside ``wide`` (None = unbounded)."""
    wlo, whi = (-math.inf if wide[2] is None else wide[2]), (math.inf if wide[3] is None else wide[3])
    nlo, nhi = (-math.inf if narrow[2] is None else narrow[2]), (math.inf if narrow[3] is None else narrow[3])
    return tuple(wide[:2]) == tuple(narrow[:2]) and wlo <= nlo and nhi <= whi


def refilter(df: pd.DataFrame, thresholds: Thresholds) -> pd.DataFrame:
    """Pass flags of stored results under narrower thresholds (no recomputation).

    Valid only when every range of ``thresholds`` lies inside the ranges the results were
    computed with: a design that failed a stage there fails here too, and the indices of
    every design that passed there are all computed.
    """
    out = df.copy()
    ok = out["passed"].astype(bool).to_numpy().copy()
    for idx in INDEX_NAMES:
        ok &= thresholds[idx].passes(out[idx].to_numpy(float))
    out["passed"] = ok
    return out


@dataclasses.dataclass
class SearchResult:
    """A design search (all drawn designs) and where it came from."""

    results: pd.DataFrame
    config: dict
    path: Path
    source: str          # "cache", "cache (refiltered from a wider run)", or "computed"
    elapsed_s: float     # wall time of the search when it was computed [s]

    @property
    def passed(self) -> pd.DataFrame:
        return self.results[self.results["passed"].astype(bool)].reset_index(drop=True)


def cached_search(n_sets: int, seed: int, thresholds: Thresholds, results_dir: str | Path | None = None,
                  method: str = "random", workers: int | None = None, progress: bool = True) -> SearchResult:
    """The design search of Section 2.3, from ``results_dir`` if it was run before.

    The cache file is ``results_dir/doe-<key>.parquet`` with the configuration key of
    :func:`robusthunt.doe.make_setup` (N, seed, sampling, thresholds, vehicle file hash,
    hunting rule, index settings, design space, package version).  If it is missing, any
    stored run of the same configuration except for *wider* thresholds is used, its pass
    flags recomputed with :func:`refilter`.  Otherwise the search is run with
    :func:`robusthunt.doe.run` and stored.
    """
    import time

    from . import doe

    results_dir = Path(results_dir) if results_dir is not None else paths.RESULTS
    setup = doe.make_setup(n_sets=n_sets, seed=seed, thresholds=thresholds, method=method)
    want = setup.config()
    path = results_dir / f"doe-{setup.key()}.parquet"

    def elapsed(info):
        return float(info.get("run", {}).get("elapsed_s_this_session", math.nan))

    if path.exists():
        df, info = doe.load_results(path)
        return SearchResult(df, info, path, "cache", elapsed(info))
    if results_dir.is_dir():
        for cand in sorted(results_dir.glob("*.parquet")):
            cfg = _stored_config(cand)
            if not cfg or not isinstance(cfg.get("thresholds"), dict):
                continue
            same = all(json.dumps(cfg.get(k), sort_keys=True) == json.dumps(want.get(k), sort_keys=True)
                       for k in want if k not in ("thresholds", "order", "chunk_size", "std_par_early_reject"))
            if same and all(_contains(cfg["thresholds"][i], want["thresholds"][i]) for i in INDEX_NAMES):
                df, info = doe.load_results(cand)
                identical = all(json.dumps(cfg["thresholds"][i]) == json.dumps(want["thresholds"][i])
                                for i in INDEX_NAMES)
                return SearchResult(refilter(df, thresholds), info, cand,
                                    "cache" if identical else "cache (refiltered from a run with wider thresholds)",
                                    elapsed(info))
    t0 = time.perf_counter()
    df = doe.run(n_sets=n_sets, seed=seed, out=path, thresholds=thresholds, method=method, workers=workers,
                 progress=progress, resume=doe.run_dir_for(path).exists())
    wall = time.perf_counter() - t0
    df, info = doe.load_results(path)
    return SearchResult(df, info, path, "computed", wall)


# =============================================================================== numbers.tex
_MACRO = re.compile(r"^[A-Za-z]+$")


def check_macro_name(name: str) -> str:
    """A LaTeX macro name: letters only (no digits, no underscores)."""
    if not isinstance(name, str) or not _MACRO.match(name):
        raise ValueError(f"macro name {name!r}: must be letters only (LaTeX control words), e.g. 'nPassed'")
    return name


_DIGIT_WORDS = ("Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine")


def macro_key(*parts) -> str:
    """Join parts into a macro name: ``macro_key("zetaLow", "s", 1)`` → ``zetaLowSOne``."""
    out = ""
    for p in parts:
        s = str(p)
        s = "".join(_DIGIT_WORDS[int(ch)] if ch.isdigit() else ch for ch in s)
        s = re.sub(r"[^A-Za-z]+(.)", lambda m: m.group(1).upper(), s)
        s = re.sub(r"[^A-Za-z]", "", s)
        out += s[:1].upper() + s[1:] if out else s
    return check_macro_name(out)


def fmt(x, digits: int = 3, signed: bool = False, thousands: bool = True) -> str:
    """A number as LaTeX text: fixed decimals, thousands separated by a thin space.

    Integers print without decimals; NaN → ``n/a``; ±inf → ``$>$ limit``-free ``$\\infty$``.
    """
    if x is None:
        return "n/a"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        s = f"{int(x):,}" if thousands else str(int(x))
        return s.replace(",", r"\,")
    xf = float(x)
    if math.isnan(xf):
        return "n/a"
    if math.isinf(xf):
        return r"$\infty$" if xf > 0 else r"$-\infty$"
    s = f"{xf:{'+' if signed else ''},.{digits}f}" if thousands else f"{xf:{'+' if signed else ''}.{digits}f}"
    s = s.replace(",", r"\,")
    return s.replace("-", "$-$") if s.startswith("-") else s


def update_numbers(folder: str | Path, section: str, values: Mapping[str, str]) -> Path:
    """Store a notebook's macros and rebuild ``folder/numbers.tex`` from every fragment.

    Args:
        folder: the ``generated`` folder of the output (``paper/generated``).
        section: fragment name (one per notebook, e.g. ``"03"``).
        values: macro name (letters only) -> LaTeX text (already formatted, see :func:`fmt`).
    Returns the path of ``numbers.tex``.  A name defined in two fragments is an error.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    vals = {}
    for k, v in values.items():
        check_macro_name(k)
        if not isinstance(v, str):
            raise TypeError(f"macro {k}: value must be formatted LaTeX text (str), got {type(v).__name__}")
        vals[k] = v
    frag = folder / f"numbers-{section}.json"
    frag.write_text(json.dumps(vals, indent=1, sort_keys=True, ensure_ascii=False) + "\n", encoding="utf-8")
    return write_numbers(folder)


def read_fragments(folder: str | Path) -> dict[str, dict[str, str]]:
    """All macro fragments of ``folder`` → {section: {name: text}}."""
    out = {}
    for p in sorted(Path(folder).glob("numbers-*.json")):
        out[p.stem.removeprefix("numbers-")] = json.loads(p.read_text(encoding="utf-8"))
    return out


def write_numbers(folder: str | Path) -> Path:
    """(Re)write ``folder/numbers.tex`` from the fragments in ``folder``."""
    folder = Path(folder)
    seen: dict[str, str] = {}
    lines = ["% Generated by the notebooks (robusthunt.report.update_numbers); do not edit.",
             "% One macro per number quoted in paper/main.tex."]
    for section, vals in read_fragments(folder).items():
        lines.append(f"% --- from notebook {section}")
        for k in sorted(vals):
            if k in seen:
                raise ValueError(f"macro \\{k} defined by notebook {seen[k]} and by notebook {section}")
            seen[k] = section
            lines.append(f"\\newcommand{{\\{k}}}{{{vals[k]}}}")
    path = folder / "numbers.tex"
    text = "\n".join(lines) + "\n"
    tmp = path.with_suffix(".tex.tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(path)
    return path


def parse_numbers(path: str | Path) -> dict[str, str]:
    """Read back ``numbers.tex`` → {macro name: text} (for tests and checks)."""
    out = {}
    for m in re.finditer(r"^\\newcommand\{\\([A-Za-z]+)\}\{(.*)\}$", Path(path).read_text(encoding="utf-8"), re.M):
        out[m.group(1)] = m.group(2)
    return out


# =============================================================================== LaTeX tables
_TEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


def tex_escape(text) -> str:
    """Plain text → LaTeX (escapes & % $ # _ { } ~ ^ \\)."""
    return "".join(_TEX_SPECIAL.get(ch, ch) for ch in str(text))


def latex_table(header: Sequence[str] | Sequence[Sequence[str]], rows: Sequence[Sequence[str]], colspec: str,
                caption: str | None = None, label: str | None = None, notes: str | None = None,
                long: bool = False, size: str = r"\small", midrules_after: Iterable[int] = ()) -> str:
    """A booktabs table.  Cells are LaTeX already (use :func:`tex_escape` for plain text).

    Args:
        header: one header row, or several (e.g. a grouping row with ``\\multicolumn``).
        rows: body rows; each must have as many cells as ``colspec`` has columns.
        colspec: tabular column specification, e.g. ``"lrrr"``.
        long: a ``longtable`` (page-breaking) instead of ``table`` + ``tabular``.
        midrules_after: body row indices after which to draw a ``\\midrule``.
    """
    ncol = len(re.findall(r"[lcrpXmb](?:\{[^}]*\})?", re.sub(r"@\{[^}]*\}|>\{[^}]*\}|<\{[^}]*\}", "", colspec)))
    heads = [header] if header and isinstance(header[0], str) else list(header)
    for r in rows:
        if len(r) != ncol:
            raise ValueError(f"row {list(r)!r} has {len(r)} cells, the table has {ncol} columns")
    mids = set(midrules_after)
    body = []
    for i, r in enumerate(rows):
        body.append(" & ".join(r) + r" \\")
        if i in mids and i != len(rows) - 1:
            body.append(r"\midrule")
    head = [" & ".join(h) + r" \\" for h in heads]
    out = ["% Generated by robusthunt.report; do not edit."]
    if long:
        out += [r"\begingroup" + size, rf"\begin{{longtable}}{{{colspec}}}"]
        if caption:
            out.append(rf"\caption{{{caption}}}" + (rf"\label{{{label}}}" if label else "") + r"\\")
        out += [r"\toprule", *head, r"\midrule", r"\endfirsthead", r"\toprule", *head, r"\midrule", r"\endhead",
                r"\bottomrule", r"\endlastfoot", *body, r"\end{longtable}"]
        if notes:
            out.append(rf"\par\footnotesize {notes}\par")
        out.append(r"\endgroup")
    else:
        out += [r"\begin{table}[htbp]", r"\centering", size]
        if caption:
            out.append(rf"\caption{{{caption}}}" + (rf"\label{{{label}}}" if label else ""))
        out += [rf"\begin{{tabular}}{{{colspec}}}", r"\toprule", *head, r"\midrule", *body, r"\bottomrule",
                r"\end{tabular}"]
        if notes:
            out.append(rf"\par\smallskip\parbox{{0.95\linewidth}}{{\footnotesize {notes}}}")
        out.append(r"\end{table}")
    return "\n".join(out) + "\n"


def write_tex(folder: str | Path, name: str, text: str) -> Path:
    """Write ``folder/name.tex``; returns the path."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / f"{name}.tex"
    p.write_text(text, encoding="utf-8")
    return p


def fmt_bound(x: float) -> str:
    """A threshold as the paper prints it: at least 2 and at most 3 decimals (-0.40, 0.045)."""
    if not math.isfinite(x):
        return fmt(x)
    s = f"{x:.3f}"
    if s.endswith("0"):
        s = s[:-1]
    return s.replace("-", "$-$") if s.startswith("-") else s


def threshold_text(lo: float, hi: float) -> str:
    """A range as the paper writes it: ``[-0.40, 0.05]``, ``$\\leq$ 0.045`` or ``$\\geq$ ...``."""
    if math.isfinite(lo) and math.isfinite(hi):
        return f"[{fmt_bound(lo)}, {fmt_bound(hi)}]"
    if math.isfinite(hi):
        return rf"$\leq$ {fmt_bound(hi)}"
    if math.isfinite(lo):
        return rf"$\geq$ {fmt_bound(lo)}"
    return "any"


def threshold_macros(thresholds: Thresholds, prefix: str = "thr") -> dict[str, str]:
    """Macros of the thresholds in use: ``\\thrZetaLowMin`` ... and the ranges ``\\thrZetaLow``."""
    out = {}
    for i in INDEX_NAMES:
        c = thresholds[i]
        out[macro_key(prefix, i)] = threshold_text(c.min, c.max)
        for bound, x in (("min", c.min), ("max", c.max)):
            if math.isfinite(x):
                out[macro_key(prefix, i, bound)] = fmt_bound(x)
        out[macro_key(prefix, i, "speed")] = fmt(c.speed_kmh, 0)
        out[macro_key(prefix, i, "conicity")] = fmt(c.conicity, 2)
    return out


def index_settings_macros() -> dict[str, str]:
    """Macros of how the robustness indices are sampled (``data/index_settings.toml``)."""
    from .indices import load_index_settings
    st = load_index_settings()
    return {"nParSamples": fmt(st.n_par), "parRangePercent": fmt(100 * st.relative_range, 0),
            "lambdaRange": f"{fmt(st.conicity_min, 2)}--{fmt(st.conicity_max, 2)}", "nLambda": fmt(st.n_conicities)}


def condition_macros(conditions: Sequence[SingleIndexCondition]) -> dict[str, str]:
    """Macros of the single-index conditions: ``\\condOne`` = the range text, etc."""
    return {macro_key("cond", c.number): threshold_text(c.min, c.max) for c in conditions}


def stages_tex(stages: pd.DataFrame, thresholds: Thresholds) -> str:
    """The sequential filter of Fig. 2: designs reaching and passing each stage."""
    rows = [[INDEX_TEX[r["stage"]], threshold_text(thresholds[r["stage"]].min, thresholds[r["stage"]].max),
             fmt(int(r["reached"])), fmt(int(r["passed"])), fmt(100 * r["pass_fraction"], 1)]
            for _, r in stages.iterrows()]
    return latex_table(["Stage (in order)", "Threshold", "Reached", "Passed", r"Passed (\%)"], rows, "llrrr",
                       caption="The sequential filter of the design search (Fig. 2): designs that reached and "
                       "passed each index, in the order they were computed.", label="tab:stages")


def table1_tex(thresholds: Thresholds, paper: Thresholds | None = None) -> str:
    """Table 1: the indices, their speed and conicity, and the thresholds used.

    If ``paper`` (the thresholds of ``data/``) is given and differs, it is shown beside.
    """
    rows = []
    differs = paper is not None and any((thresholds[i].min, thresholds[i].max) != (paper[i].min, paper[i].max)
                                        for i in INDEX_NAMES)
    for i in INDEX_NAMES:
        c = thresholds[i]
        row = [INDEX_TEX[i], fmt(c.speed_kmh, 0), fmt(c.conicity, 2), threshold_text(c.min, c.max)]
        if differs:
            row.append(threshold_text(paper[i].min, paper[i].max))
        row.append(tex_escape(c.description))
        rows.append(row)
    head = ["Index", r"$v$ (km/h)", r"$\lambda_e$", "Threshold"] + (["Paper"] if differs else []) + ["Description"]
    return latex_table(head, rows, "lrrl" + ("l" if differs else "") + "l",
                       caption="Robust stability indices, their calculation conditions and thresholds (Table 1).",
                       label="tab:indices")


def table2_tex(space) -> str:
    """Table 2: the five intervals of each design parameter."""
    head = ["$N$"] + [f"{PARAM_TEX[n]} ({UNIT_TEX.get(u, u)})" for n, u in zip(space.names, space.units)]
    rows = []
    for k in range(5):
        rows.append([f"{k + 1} ({['Min', 'Small', 'Medium', 'Large', 'Max'][k]})"]
                    + [f"{space.edges[p, k]:g}--{space.edges[p, k + 1]:g}" for p in range(6)])
    return latex_table(head, rows, "lrrrrrr", caption="Calculation range and discrete intervals of the six "
                       "suspension parameters (Table 2).", label="tab:space", size=r"\footnotesize")


def appendix_table_tex(paper_rows: Sequence[Mapping], assumed_rows: Sequence[Mapping]) -> str:
    """Appendix Table 1 (the printed vehicle values) followed by every assumed value."""
    rows = []
    for r in paper_rows:
        rows.append([tex_escape(r["name"]), f"{r['value']:g}", tex_escape(r["unit"]), tex_escape(r.get("definition", "")),
                     "paper"])
    n_paper = len(rows)
    for r in assumed_rows:
        rows.append([tex_escape(r["name"]), f"{r['value']:g}", tex_escape(r["unit"]),
                     tex_escape(r.get("reason", "")) + r" \emph{Source:} " + tex_escape(r.get("source", "")),
                     r"\textbf{assumed}"])
    return latex_table(["Field", "Value", "Unit", "Definition / reason", "Origin"], rows,
                       r"l r l p{0.56\linewidth} l", caption="Vehicle model parameters: Appendix Table 1 of the "
                       "paper as printed, then every value we had to assume (data/vehicle.toml).",
                       label="tab:vehicle", long=True, size=r"\footnotesize", midrules_after=[n_paper - 1])


# =============================================================================== verdicts
REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"

#: tolerance of each Table 3 index (about the accuracy an independent model of this
#: vehicle can reach, issue 2; it includes the published values' rounding to 0.01)
TABLE3_TOLERANCE = {"zeta_low": 0.03, "zeta_norm": 0.03, "std_par": 0.01, "std_lambda": 0.02}


def value_verdict(ours: float, published: float, tol: float) -> str:
    """|ours - published| <= tol: reproduced; <= 2 tol: partly; else not (NaN: not)."""
    d = abs(float(ours) - float(published))
    if not math.isfinite(d):
        return NOT
    return REPRODUCED if d <= tol else PARTLY if d <= 2 * tol else NOT


def count_verdict(ours: int, n_sets: int, published: int, published_n: int = PAPER_N_SETS) -> tuple[float, float, str]:
    """Compare a count of passing designs with the paper's, per design drawn.

    Returns (our count scaled to ``published_n`` designs, ratio scaled/published, verdict):
    reproduced if the ratio is within [0.75, 1.33], partly within [0.5, 2], else not.
    """
    scaled = ours * published_n / n_sets
    ratio = scaled / published if published else math.nan
    if not math.isfinite(ratio):
        return scaled, ratio, NOT
    v = REPRODUCED if 0.75 <= ratio <= 4 / 3 else PARTLY if 0.5 <= ratio <= 2 else NOT
    return scaled, ratio, v


def verdict_tex(v: str) -> str:
    """A verdict as coloured LaTeX text."""
    colour = {REPRODUCED: "ForestGreen", PARTLY: "Orange", NOT: "BrickRed"}.get(v, "black")
    return rf"\textcolor{{{colour}}}{{{v}}}"


def table3_frame(ours: pd.DataFrame, published: pd.DataFrame) -> pd.DataFrame:
    """Long comparison of Table 3: set, index, published, ours, difference, tolerance, verdict."""
    rows = []
    for i, s in enumerate(published["set"]):
        for idx in INDEX_NAMES:
            p, o = float(published[idx].iloc[i]), float(ours[idx].iloc[i])
            tol = TABLE3_TOLERANCE[idx]
            rows.append({"set": s, "index": idx, "published": p, "ours": o, "difference": o - p,
                         "tolerance": tol, "verdict": value_verdict(o, p, tol)})
    return pd.DataFrame(rows)


def table3_tex(published: pd.DataFrame, ours: pd.DataFrame) -> str:
    """Table 3: the six typical sets, the published indices and ours (same parameters)."""
    head1 = [r"\multicolumn{7}{c}{Parameters (kN/mm, kN\,s/m)}"] + [
        rf"\multicolumn{{2}}{{c}}{{{INDEX_TEX[i]}}}" for i in INDEX_NAMES]
    head2 = ["Set"] + [PARAM_TEX[c] for c in units.DESIGN_COLUMNS] + ["paper", "ours"] * 4
    rows = []
    for i, s in enumerate(published["set"]):
        r = [rf"$s_{{{str(s).lstrip('s')}}}$"] + [f"{published[c].iloc[i]:g}" for c in units.DESIGN_COLUMNS]
        for idx in INDEX_NAMES:
            r += [fmt(published[idx].iloc[i], 2), fmt(ours[idx].iloc[i], 3)]
        rows.append(r)
    return latex_table([head1, head2], rows, "l" + "r" * 6 + "rr" * 4,
                       caption="Typical parameter sets $s_1$--$s_6$ and their robust stability indices: the "
                       "published values (paper) and ours, computed for the same parameters (Table 3).",
                       label="tab:sets", size=r"\scriptsize")


def table3_report_tex(frame: pd.DataFrame) -> str:
    """Reproduction report, part 1: the 24 values of Table 3 with difference and verdict."""
    rows = []
    for _, r in frame.iterrows():
        rows.append([rf"$s_{{{str(r['set']).lstrip('s')}}}$", INDEX_TEX[r["index"]], fmt(r["published"], 2),
                     fmt(r["ours"], 3), fmt(r["difference"], 3, signed=True), fmt(r["tolerance"], 2),
                     verdict_tex(r["verdict"])])
    return latex_table(["Set", "Index", "Published", "Ours", "Difference", "Tolerance", "Verdict"], rows, "llrrrrl",
                       caption="Reproduction of the 24 index values of Table 3.", label="tab:repro-table3",
                       long=True, size=r"\footnotesize", midrules_after=range(3, len(rows), 4))


def counts_report_tex(rows: Sequence[Mapping]) -> str:
    """Reproduction report, part 2: condition counts (keys: name, published, ours, n_sets,
    scaled, ratio, verdict)."""
    body = []
    for r in rows:
        body.append([tex_escape(r["name"]), fmt(int(r["published"])), f"{fmt(int(r['ours']))} of {fmt(int(r['n_sets']))}",
                     fmt(r["scaled"], 1), fmt(r["ratio"], 2), verdict_tex(r["verdict"])])
    return latex_table(["Condition", r"Published (of 50\,000)", "Ours", r"Ours per 50\,000", "Ratio", "Verdict"], body,
                       "lrrrrl", caption="Passing designs of the three single-index conditions (Sections 3.3--3.5).",
                       label="tab:repro-counts")


def rules_report_tex(rules: Sequence["RuleCheck"], caption: str, label: str) -> str:
    """Reproduction report, part 3: matching rules, paper's statement vs our evidence."""
    body = [[r.where, r.statement, r.evidence, verdict_tex(r.verdict)] for r in rules]
    return latex_table(["Where", "Paper states", "Our data", "Verdict"], body,
                       r"p{0.09\linewidth} p{0.33\linewidth} p{0.37\linewidth} l", caption=caption, label=label,
                       long=True, size=r"\footnotesize")


@dataclasses.dataclass(frozen=True)
class RuleCheck:
    """One matching rule of the paper checked against our data (LaTeX text fields)."""

    key: str
    where: str
    statement: str
    evidence: str
    verdict: str


def verdict_counts(verdicts: Iterable[str]) -> dict[str, int]:
    """Number of reproduced / partly / not reproduced verdicts."""
    v = list(verdicts)
    return {REPRODUCED: v.count(REPRODUCED), PARTLY: v.count(PARTLY), NOT: v.count(NOT)}


# =============================================================================== matching rules
def _spearman(x, y) -> tuple[float, float]:
    """Spearman rank correlation and its two-sided p-value (NaN for < 5 points or constant data)."""
    from scipy import stats
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 5 or np.ptp(x) == 0 or np.ptp(y) == 0:
        return math.nan, math.nan
    r = stats.spearmanr(x, y)
    return float(r.statistic), float(r.pvalue)


def _rho_text(name_a: str, name_b: str, rho: float, p: float, n: int) -> str:
    if not math.isfinite(rho):
        return rf"$\rho$({name_a}, {name_b}) undefined ($n$ = {n})"
    return rf"$\rho$({name_a}, {name_b}) = {fmt(rho, 2)} ($p$ = {fmt(p, 3)}, $n$ = {n})"


def _negative(rho: float, p: float) -> bool:
    return math.isfinite(rho) and rho < 0 and p < 0.05


def _positive(rho: float, p: float) -> bool:
    return math.isfinite(rho) and rho > 0 and p < 0.05


def _grade(k: int, n: int) -> str:
    """All of n criteria met: reproduced; some: partly; none: not."""
    return REPRODUCED if k == n else PARTLY if k > 0 else NOT


def _counts_text(counts: Sequence[int]) -> str:
    return ", ".join(str(int(c)) for c in counts)


def _both_decrease(key: str, where: str, statement: str, df: pd.DataFrame, x: str, ys: Sequence[str],
                   S: Mapping[str, str], suffix: str) -> "RuleCheck":
    """A rule "as x increases, both ys decrease": Spearman ρ of x with each y, graded on how
    many are significantly negative."""
    rho = [_spearman(df[x], df[y]) if len(df) else (math.nan, math.nan) for y in ys]
    evidence = "; ".join(_rho_text(S[x], S[y], r, p, len(df)) for y, (r, p) in zip(ys, rho)) + suffix
    return RuleCheck(key, where, statement, evidence, _grade(sum(_negative(r, p) for r, p in rho), len(ys)))


def rule_checks_search(passed: pd.DataFrame, conditions: Sequence[SingleIndexCondition], space) -> list[RuleCheck]:
    """The matching rules of Sections 3.1-3.5 checked on our passing designs.

    Args:
        passed: the designs that passed Table 1 (columns kpx ... kncsy in the paper's
            units and the four indices).
        conditions: the three single-index conditions of Section 3.2.
        space: the design space (Table 2) whose intervals define Min ... Max.
    Each rule states the paper's claim, the statistic we computed, and a verdict; the
    criteria are written in the evidence text.  "Small" means interval 1-2 (Min, Small),
    "large" 4-5 (Large, Max); a correlation counts when its Spearman p-value < 0.05.
    """
    P = {c: i for i, c in enumerate(units.DESIGN_COLUMNS)}
    S = PARAM_TEX
    b = space.bins(passed[list(units.DESIGN_COLUMNS)].to_numpy(float)) if len(passed) else np.zeros((0, 6), int)
    out: list[RuleCheck] = []

    def per_bin(col, mask=None):
        bb = b[:, P[col]] if mask is None else b[mask, P[col]]
        return np.array([(bb == k).sum() for k in range(1, 6)])

    # --- Fig. 4: kncsx
    c = per_bin("kncsx")
    mono = bool(np.all(np.diff(c) <= 0))
    ok = [int(np.argmax(c)) == 0 if c.sum() else False, mono]
    out.append(RuleCheck("kncsxFewer", "3.1, Fig. 4",
                         rf"Most passing designs have {S['kncsx']} in Min; the larger {S['kncsx']}, the fewer.",
                         rf"designs per {S['kncsx']} interval 1--5: {_counts_text(c)}; largest in Min: "
                         f"{fmt(ok[0])}; never increasing: {fmt(mono)}.", _grade(sum(ok), 2)))
    m1 = b[:, P["kncsx"]] == 1 if len(b) else np.zeros(0, bool)
    cells = {(i, j) for i, j in zip(b[m1, P["kpx"]], b[m1, P["csx"]])} if len(b) else set()
    out.append(RuleCheck("kncsxMinEverywhere", "3.1, Fig. 4",
                         rf"With {S['kncsx']} in Min, passing designs appear whatever {S['kpx']} and {S['csx']}.",
                         rf"{len(cells)} of the 25 ({S['kpx']}, {S['csx']}) interval pairs hold a passing design "
                         rf"with {S['kncsx']} in Min (reproduced: 25; partly: $\geq$ 20).",
                         REPRODUCED if len(cells) == 25 else PARTLY if len(cells) >= 20 else NOT))
    out.append(_both_decrease("kncsxLongitudinal", "3.1, Fig. 4",
                              rf"As {S['kncsx']} increases, {S['kpx']} and {S['csx']} must decrease.",
                              passed, "kncsx", ("kpx", "csx"), S, " (both negative: reproduced)."))
    m3 = b[:, P["kncsx"]] == 3 if len(b) else np.zeros(0, bool)
    r, p = _spearman(passed["kpx"][m3], passed["csx"][m3]) if m3.sum() else (math.nan, math.nan)
    out.append(RuleCheck("kncsxMedium", "3.1, Fig. 4",
                         rf"With {S['kncsx']} in Medium, a larger {S['csx']} needs a smaller {S['kpx']}, and vice versa.",
                         _rho_text(S["kpx"], S["csx"], r, p, int(m3.sum())) + rf" among designs with {S['kncsx']} in Medium.",
                         REPRODUCED if _negative(r, p) else PARTLY if math.isfinite(r) and r < 0 else NOT))
    # --- Fig. 5: csy
    c = per_bin("csy")
    rising = bool(np.all(np.diff(c) >= 0))
    ok = [int(np.argmax(c)) == 4 if c.sum() else False, rising]
    out.append(RuleCheck("csyMore", "3.1, Fig. 5", rf"The larger {S['csy']}, the more passing designs.",
                         rf"designs per {S['csy']} interval 1--5: {_counts_text(c)}; largest in Max: {fmt(ok[0])}; "
                         f"never decreasing: {fmt(rising)}.", _grade(sum(ok), 2)))
    m2 = b[:, P["csy"]] == 2 if len(b) else np.zeros(0, bool)
    r, p = _spearman(passed["kpx"][m2], passed["kpy"][m2]) if m2.sum() else (math.nan, math.nan)
    out.append(RuleCheck("csySmall", "3.1, Fig. 5",
                         rf"With {S['csy']} in Small, {S['kpx']} and {S['kpy']} are negatively correlated.",
                         _rho_text(S["kpx"], S["kpy"], r, p, int(m2.sum())) + rf" among designs with {S['csy']} in Small.",
                         REPRODUCED if _negative(r, p) else PARTLY if math.isfinite(r) and r < 0 else NOT))

    r, p = _spearman(passed["zeta_low"], passed["std_lambda"]) if len(passed) else (math.nan, math.nan)
    out.append(RuleCheck("lowVsLambda", "3.2", r"$\zeta_{low}$ and $\mathrm{std}(\zeta_\lambda)$ conflict: designs "
                         r"more stable at low conicity are more sensitive to conicity.",
                         _rho_text(INDEX_TEX["zeta_low"], INDEX_TEX["std_lambda"], r, p, len(passed))
                         + " among the passing designs (expected negative).",
                         REPRODUCED if _negative(r, p) else PARTLY if math.isfinite(r) and r < 0 else NOT))

    # --- Section 3.2, Fig. 6
    groups = {c.number: passed[c.passes(passed[c.index].to_numpy(float))] for c in conditions}
    med = {k: {i: float(np.median(g[i])) if len(g) else math.nan for i in INDEX_NAMES} for k, g in groups.items()}
    ns = {k: len(g) for k, g in groups.items()}

    def mtxt(i):
        return ", ".join(f"{fmt(med[k][i], 3)}" for k in sorted(med))

    if all(ns.get(k, 0) for k in (1, 2, 3)):
        a = [med[1]["zeta_low"] < min(med[2]["zeta_low"], med[3]["zeta_low"]),
             med[1]["zeta_norm"] < min(med[2]["zeta_norm"], med[3]["zeta_norm"])]
        out.append(RuleCheck("firstMostStable", "3.2, Fig. 6",
                             r"The First Condition has the smallest $\zeta_{low}$ and $\zeta_{norm}$.",
                             rf"medians (First, Second, Third): {INDEX_TEX['zeta_low']} {mtxt('zeta_low')}; "
                             rf"{INDEX_TEX['zeta_norm']} {mtxt('zeta_norm')}.", _grade(sum(a), 2)))
        a = [med[1]["std_par"] > min(med[2]["std_par"], med[3]["std_par"]),
             med[1]["std_lambda"] > max(med[2]["std_lambda"], med[3]["std_lambda"])]
        out.append(RuleCheck("firstLeastRobust", "3.2, Fig. 6",
                             r"The First Condition has larger $\mathrm{std}(\zeta_{par})$ and (especially) $\mathrm{std}(\zeta_\lambda)$ "
                             "than the other two.",
                             rf"medians (First, Second, Third): {INDEX_TEX['std_par']} {mtxt('std_par')}; "
                             rf"{INDEX_TEX['std_lambda']} {mtxt('std_lambda')}.", _grade(sum(a), 2)))
        a = med[3]["std_lambda"] < min(med[1]["std_lambda"], med[2]["std_lambda"])
        out.append(RuleCheck("thirdMostRobust", "3.2, Fig. 6", r"The Third Condition has the smallest $\mathrm{std}(\zeta_\lambda)$.",
                             rf"medians of {INDEX_TEX['std_lambda']} (First, Second, Third): {mtxt('std_lambda')}.",
                             REPRODUCED if a else NOT))
        sim = [abs(med[2]["zeta_low"] - med[3]["zeta_low"]) <= 0.05,
               abs(med[2]["std_lambda"] - med[3]["std_lambda"]) <= 0.02]
        better = med[2]["zeta_norm"] < med[3]["zeta_norm"]
        out.append(RuleCheck("secondVsThird", "3.2, Fig. 6",
                             r"Second and Third Conditions have similar $\zeta_{low}$ and $\mathrm{std}(\zeta_\lambda)$; the "
                             r"Second has the better $\zeta_{norm}$.",
                             rf"median differences (Second $-$ Third): {INDEX_TEX['zeta_low']} "
                             f"{fmt(med[2]['zeta_low'] - med[3]['zeta_low'], 3, signed=True)}, {INDEX_TEX['std_lambda']} "
                             f"{fmt(med[2]['std_lambda'] - med[3]['std_lambda'], 3, signed=True)}, {INDEX_TEX['zeta_norm']} "
                             f"{fmt(med[2]['zeta_norm'] - med[3]['zeta_norm'], 3, signed=True)} (similar: within 0.05 "
                             "and 0.02).", _grade(sum(sim) + better, 3)))
    else:
        out.append(RuleCheck("conditionsCompared", "3.2, Fig. 6", "Comparisons of the three conditions (Fig. 6).",
                             "a condition has no designs in this run: " + ", ".join(f"{k}: {n}" for k, n in ns.items()), NOT))

    def frac(mask):
        return float(np.mean(mask)) if len(mask) else math.nan

    def cb(k):
        g = groups.get(k, passed.iloc[:0])
        return g, (space.bins(g[list(units.DESIGN_COLUMNS)].to_numpy(float)) if len(g) else np.zeros((0, 6), int))

    # --- Section 3.3 (First Condition)
    g, gb = cb(1)
    f_csy, f_kn = frac(gb[:, P["csy"]] >= 4), frac(gb[:, P["kncsx"]] <= 2)
    ok = sum(x >= 0.8 for x in (f_csy, f_kn) if math.isfinite(x))
    out.append(RuleCheck("firstCsyKncsx", "3.3, Fig. 7",
                         rf"Low-conicity stability needs a larger {S['csy']} (p4) and a smaller {S['kncsx']} (p5).",
                         rf"of {len(g)} designs: {fmt(100 * f_csy, 0)}\,\% have {S['csy']} large, "
                         rf"{fmt(100 * f_kn, 0)}\,\% {S['kncsx']} small (reproduced: both $\geq$ 80\,\%).",
                         REPRODUCED if ok == 2 else PARTLY if ok == 1 or (min(f_csy, f_kn) > 0.5) else NOT))
    r, p = _spearman(g["kpx"], g["kpy"]) if len(g) else (math.nan, math.nan)
    out.append(RuleCheck("firstKpxKpy", "3.3, Fig. 7", rf"In the First Condition {S['kpx']} and {S['kpy']} are negatively correlated.",
                         _rho_text(S["kpx"], S["kpy"], r, p, len(g)) + ".",
                         REPRODUCED if _negative(r, p) else PARTLY if math.isfinite(r) and r < 0 else NOT))
    # --- Section 3.4 (Second Condition)
    g, gb = cb(2)
    t1 = (gb[:, P["csx"]] >= 4) & (gb[:, P["csy"]] <= 2) & (gb[:, P["kpx"]] <= 2)
    t2 = (gb[:, P["csy"]] >= 4) & (gb[:, P["csx"]] <= 2) & (gb[:, P["kncsx"]] <= 2)
    share = frac(t1 | t2)
    v = (REPRODUCED if t1.any() and t2.any() and share >= 0.5 else
         PARTLY if t1.any() and t2.any() and share >= 0.25 else NOT)
    out.append(RuleCheck("secondTwoTypes", "3.4, Fig. 8",
                         rf"Two matching types ensure parameter robustness: large {S['csx']} with small {S['csy']} and "
                         rf"{S['kpx']}; or large {S['csy']} with small {S['csx']} and {S['kncsx']}.",
                         rf"of {len(g)} designs, {int(t1.sum())} are of the first type and {int(t2.sum())} of the second "
                         rf"({fmt(100 * share, 0)}\,\% together; random designs: 13\,\%; reproduced: both present and "
                         r"$\geq$ 50\,\%).", v))
    c = np.array([(gb[:, P["kncsy"]] == k).sum() for k in range(1, 6)])
    if c.sum() >= 5:
        from scipy import stats
        pchi = float(stats.chisquare(c).pvalue)
        mean_bin = float(np.sum(c * np.arange(1, 6)) / c.sum())
        v = REPRODUCED if pchi >= 0.05 else PARTLY if abs(mean_bin - 3) <= 0.5 else NOT
        ev = (rf"designs per {S['kncsy']} interval: {_counts_text(c)}; $\chi^2$ test of a uniform spread "
              rf"$p$ = {fmt(pchi, 3)}; mean interval {fmt(mean_bin, 2)}.")
    else:
        v, ev = NOT, f"only {int(c.sum())} designs."
    out.append(RuleCheck("secondKncsy", "3.4, Fig. 8", rf"{S['kncsy']} has no obvious effect on parameter robustness "
                         "(its distribution is roughly symmetric).", ev, v))
    # --- Section 3.5 (Third Condition)
    g, gb = cb(3)
    f = frac(gb[:, P["csx"]] == 1)
    out.append(RuleCheck("thirdCsxMin", "3.5, Fig. 9", rf"Conicity robustness needs {S['csx']} in Min.",
                         rf"{fmt(100 * f, 0)}\,\% of {len(g)} designs have {S['csx']} in Min "
                         r"(reproduced: $\geq$ 90\,\%; partly: $\geq$ 60\,\%).",
                         REPRODUCED if f >= 0.9 else PARTLY if f >= 0.6 else NOT))
    sub = gb[gb[:, P["csx"]] == 1] if len(gb) else gb
    full = [n for n in units.DESIGN_COLUMNS if n != "csx" and len(sub) and len(set(sub[:, P[n]])) == 5]
    out.append(RuleCheck("thirdOthersFree", "3.5, Fig. 9",
                         rf"With {S['csx']} in Min the other five parameters may lie in any of the five intervals.",
                         rf"{len(full)} of the other 5 parameters occupy all five intervals among the {len(sub)} designs "
                         rf"with {S['csx']} in Min (partly: $\geq$ 3).",
                         REPRODUCED if len(full) == 5 else PARTLY if len(full) >= 3 else NOT))
    out.append(_both_decrease("thirdKncsx", "3.5, Fig. 10",
                              rf"For conicity robustness, as {S['kncsx']} increases {S['kpx']} and {S['csy']} must decrease.",
                              g, "kncsx", ("kpx", "csy"), S, "."))
    return out


TYPE1, TYPE2 = ("s2", "s3"), ("s5", "s6")


def _hunting_slope(locus: pd.DataFrame, by: str, f_lo: float, f_hi: float, x_min: float = 60.0) -> tuple[float, int]:
    """Least-squares slope of the hunting ζ against ``by`` over the steps where the
    rule's hunting mode lies in [f_lo, f_hi] Hz (and ``by`` >= x_min); (slope, points)."""
    h = locus[locus["hunting"] & (locus["freq_hz"] >= f_lo) & (locus["freq_hz"] <= f_hi) & (locus[by] >= x_min)]
    if len(h) < 3:
        return math.nan, len(h)
    return float(np.polyfit(h[by].to_numpy(float), h["zeta"].to_numpy(float), 1)[0]), len(h)


def hunting_curve(locus: pd.DataFrame, by: str) -> pd.Series:
    """The hunting ζ at each step of a root locus (index: speed or conicity)."""
    h = locus[locus["hunting"]]
    return pd.Series(h["zeta"].to_numpy(float), index=h[by].to_numpy(float)).sort_index()


def rule_checks_sets(ours: pd.DataFrame, published: pd.DataFrame, thresholds: Thresholds,
                     speed_loci: Mapping[str, pd.DataFrame], conicity_loci: Mapping[str, pd.DataFrame],
                     maps: Mapping[str, np.ndarray], map_speeds, map_conicities) -> list[RuleCheck]:
    """The statements of Section 4 and the conclusions, checked on the typical sets.

    Args:
        ours, published: indices of s1-s6 (rows in the order of ``published["set"]``).
        thresholds: Table 1 (the sets were chosen among passing designs).
        speed_loci, conicity_loci: set -> root-locus tables (Figs. 11, 12).
        maps, map_speeds, map_conicities: set -> hunting-ζ map (Fig. 13) and its axes.
    Where a statement is about Table 3, it is also checked on the published values.
    """
    sets = [str(s) for s in published["set"]]
    O = {s: ours.iloc[i] for i, s in enumerate(sets)}
    Pb = {s: published.iloc[i] for i, s in enumerate(sets)}
    out: list[RuleCheck] = []

    def both(pred):
        return pred(O), pred(Pb)

    def vtext(flags):
        return f"ours {fmt(flags[0])}, paper's Table 3 {fmt(flags[1])}"

    passes = {s: all(thresholds[i].passes([O[s][i]])[0] for i in INDEX_NAMES) for s in sets}
    k = sum(passes.values())
    fails = {s: [INDEX_TEX[i] for i in INDEX_NAMES if not thresholds[i].passes([O[s][i]])[0]] for s in sets}
    out.append(RuleCheck("setsPass", "4, Table 3", "The six typical sets satisfy all thresholds of Table 1 "
                         "(they were picked among passing designs).",
                         f"{k} of 6 pass with our indices" + ("" if k == 6 else "; failing: " + "; ".join(
                             f"$s_{s[1:]}$ ({', '.join(f)})" for s, f in fails.items() if f)) + ".",
                         _grade(k, 6) if k < 6 else REPRODUCED))
    f = both(lambda T: (T["s2"]["zeta_low"] < T["s3"]["zeta_low"], T["s2"]["std_lambda"] > T["s3"]["std_lambda"]))
    out.append(RuleCheck("sTwoVsThree", "4, Table 3", r"Compared with $s_3$, $s_2$ has the better low-conicity "
                         r"stability but the worse conicity robustness.",
                         rf"$\zeta_{{low}}$ {fmt(O['s2']['zeta_low'], 3)} vs {fmt(O['s3']['zeta_low'], 3)}; "
                         rf"$\mathrm{{std}}(\zeta_\lambda)$ {fmt(O['s2']['std_lambda'], 3)} vs {fmt(O['s3']['std_lambda'], 3)} "
                         f"(both hold: {vtext((all(f[0]), all(f[1])))}).", _grade(sum(f[0]), 2)))
    f = both(lambda T: (T["s6"]["zeta_low"] < T["s5"]["zeta_low"], T["s6"]["zeta_norm"] < T["s5"]["zeta_norm"]))
    out.append(RuleCheck("sSixVsFive", "4, Table 3", r"$s_6$ (smaller $k_{px}$) has better low- and normal-conicity "
                         r"stability than $s_5$.",
                         rf"$\zeta_{{low}}$ {fmt(O['s6']['zeta_low'], 3)} vs {fmt(O['s5']['zeta_low'], 3)}; "
                         rf"$\zeta_{{norm}}$ {fmt(O['s6']['zeta_norm'], 3)} vs {fmt(O['s5']['zeta_norm'], 3)} "
                         f"(both hold: {vtext((all(f[0]), all(f[1])))}).", _grade(sum(f[0]), 2)))

    def mean(T, sets_, i):
        return float(np.mean([T[s][i] for s in sets_]))

    f = both(lambda T: (mean(T, TYPE1, "zeta_norm") < mean(T, TYPE2, "zeta_norm"),
                        mean(T, TYPE2, "std_lambda") < mean(T, TYPE1, "std_lambda")))
    out.append(RuleCheck("typesTradeOff", "4, Table 3", r"Type 1 ($s_2$, $s_3$) buys a larger stability margin, "
                         r"Type 2 ($s_5$, $s_6$) a better conicity robustness.",
                         rf"mean $\zeta_{{norm}}$ Type 1 {fmt(mean(O, TYPE1, 'zeta_norm'), 3)}, Type 2 "
                         rf"{fmt(mean(O, TYPE2, 'zeta_norm'), 3)}; mean $\mathrm{{std}}(\zeta_\lambda)$ Type 1 "
                         rf"{fmt(mean(O, TYPE1, 'std_lambda'), 3)}, Type 2 {fmt(mean(O, TYPE2, 'std_lambda'), 3)} "
                         f"(both hold: {vtext((all(f[0]), all(f[1])))}).", _grade(sum(f[0]), 2)))
    f = both(lambda T: (mean(T, TYPE1, "zeta_low") < mean(T, TYPE2, "zeta_low"),))
    out.append(RuleCheck("typeOneLowConicity", "5", r"Type 1 has the better low-conicity stability.",
                         rf"mean $\zeta_{{low}}$ Type 1 {fmt(mean(O, TYPE1, 'zeta_low'), 3)}, Type 2 "
                         rf"{fmt(mean(O, TYPE2, 'zeta_low'), 3)} ({vtext((f[0][0], f[1][0]))}).",
                         REPRODUCED if f[0][0] else NOT))
    lim = thresholds["std_par"].max
    k = sum(O[s]["std_par"] <= lim for s in TYPE1 + TYPE2)
    kp = sum(Pb[s]["std_par"] <= lim for s in TYPE1 + TYPE2)
    out.append(RuleCheck("bothTypesRobust", "5", r"Both types achieve a good suspension-parameter robustness.",
                         rf"{k} of the 4 sets $s_2, s_3, s_5, s_6$ have $\mathrm{{std}}(\zeta_{{par}}) \leq$ {fmt(lim, 3)} "
                         rf"(paper's Table 3: {kp} of 4); ours: "
                         + ", ".join(fmt(O[s]["std_par"], 3) for s in TYPE1 + TYPE2) + ".", _grade(k, 4)))
    robust = ("s4", "s5", "s6")
    others = ("s1", "s2", "s3")
    f = both(lambda T: (max(T[s]["std_lambda"] for s in robust) < min(T[s]["std_lambda"] for s in others),))
    out.append(RuleCheck("setsFourToSix", "4, Fig. 12", r"$s_4$, $s_5$ and $s_6$ are the least affected by conicity.",
                         rf"$\mathrm{{std}}(\zeta_\lambda)$ $s_1$--$s_6$: " + ", ".join(fmt(O[s]["std_lambda"], 3) for s in sets)
                         + rf" (max of $s_4$--$s_6$ below min of $s_1$--$s_3$: {vtext((f[0][0], f[1][0]))}).",
                         REPRODUCED if f[0][0] else PARTLY if mean(O, robust, "std_lambda") < mean(O, others, "std_lambda") else NOT))

    # Fig. 11: speed loci
    s1_ = {s: _hunting_slope(speed_loci[s], "speed_kmh", 0.0, 2.0) for s in TYPE1 if s in speed_loci}
    s2_ = {s: _hunting_slope(speed_loci[s], "speed_kmh", 1.0, 4.0) for s in TYPE2 if s in speed_loci}
    ok = sum(math.isfinite(v[0]) and v[0] < 0 for v in s1_.values()) + sum(math.isfinite(v[0]) and v[0] > 0 for v in s2_.values())

    def slope_text(d):
        return "; ".join(rf"$s_{s[1:]}$ {fmt(100 * v[0], 3, signed=True)} ({v[1]} speeds)" for s, v in d.items())

    out.append(RuleCheck("speedLoci", "4, Fig. 11",
                         r"Type 1: the bogie hunting mode below 2\,Hz becomes more stable with speed; Type 2: the "
                         r"hunting modes of 1--4\,Hz become less stable with speed.",
                         r"slope of the hunting $\zeta$ per 100\,km/h where its frequency is below 2\,Hz: "
                         + slope_text(s1_) + r"; where it is within 1--4\,Hz: " + slope_text(s2_)
                         + r" (expected: negative, positive).", _grade(ok, len(s1_) + len(s2_))))
    grow = {}
    for s, loc in speed_loci.items():
        cur = hunting_curve(loc, "speed_kmh")
        grow[s] = (float(np.interp(200.0, cur.index, cur.to_numpy())), float(cur.iloc[-1]), float(cur.index[-1])) \
            if len(cur) else (math.nan, math.nan, math.nan)
    k = sum(b > a for a, b, _ in grow.values())
    out.append(RuleCheck("speedReducesDamping", "4, Fig. 11", r"As speed increases, the damping of the hunting mode "
                         r"decreases.",
                         rf"hunting $\zeta$ at 200\,km/h $\to$ the highest speed: " + ", ".join(
                             rf"$s_{s[1:]}$ {fmt(a, 2)} $\to$ {fmt(b, 2)}" for s, (a, b, _) in grow.items())
                         + f" ({k} of {len(grow)} less damped).", _grade(k, len(grow))))
    fcrit = {}
    for s, loc in speed_loci.items():
        h = loc[loc["hunting"]].sort_values("speed_kmh")
        unstable = h[h["zeta"] >= 0]
        fcrit[s] = float(unstable["freq_hz"].iloc[0]) if len(unstable) else math.nan
    k = sum(1.0 <= f <= 5.0 for f in fcrit.values())
    out.append(RuleCheck("criticalFrequency", "4, Fig. 11", r"Mostly the low-frequency hunting mode (1--5\,Hz) "
                         r"determines the critical speed.",
                         r"frequency of the hunting mode at the first unstable speed of the loci: " + ", ".join(
                             rf"$s_{s[1:]}$ {fmt(f, 1)}\,Hz" for s, f in fcrit.items()) + rf" ({k} of {len(fcrit)} in 1--5\,Hz).",
                         REPRODUCED if k > len(fcrit) / 2 else PARTLY if k else NOT))
    # Fig. 12: conicity loci
    turn = {}
    for s, loc in conicity_loci.items():
        cur = hunting_curve(loc, "conicity")
        turn[s] = float(cur.idxmin()) if len(cur) else math.nan
    lam = {s: list(hunting_curve(loc, "conicity").index) for s, loc in conicity_loci.items()}
    interior = [s for s in turn if lam[s] and lam[s][0] < turn[s] < lam[s][-1]]
    out.append(RuleCheck("conicityTurning", "4, Fig. 12", r"As conicity grows, the hunting mode's damping first "
                         r"increases, then decreases.",
                         f"{len(interior)} of {len(turn)} sets have the most stable hunting $\\zeta$ at an interior "
                         r"conicity; turning points: " + ", ".join(rf"$s_{s[1:]}$ {fmt(t, 2)}" for s, t in turn.items()) + ".",
                         _grade(len(interior), len(turn))))
    t_robust = [abs(turn[s] - 0.17) for s in robust if s in turn]
    t_other = [abs(turn[s] - 0.17) for s in others if s in turn]
    ok = bool(t_robust and t_other and np.mean(t_robust) < np.mean(t_other))
    out.append(RuleCheck("turningAtNormal", "4, Fig. 12", r"A small $\mathrm{std}(\zeta_\lambda)$ goes with the turning point "
                         r"of the hunting locus lying at the normal conicity (0.17).",
                         r"mean distance of the turning point from 0.17: $s_4$--$s_6$ "
                         f"{fmt(float(np.mean(t_robust)) if t_robust else math.nan, 3)}, $s_1$--$s_3$ "
                         f"{fmt(float(np.mean(t_other)) if t_other else math.nan, 3)}.", REPRODUCED if ok else NOT))
    # Fig. 13 (read at 350 km/h from the conicity loci, and from the maps)
    def z_at(s, lam_):
        cur = hunting_curve(conicity_loci[s], "conicity")
        return float(np.interp(lam_, cur.index.to_numpy(), cur.to_numpy())) if len(cur) else math.nan

    t1 = [s for s in ("s1", "s2", "s3") if s in conicity_loci]
    ok1 = [s for s in t1 if z_at(s, 0.30) > z_at(s, 0.17)]
    out.append(RuleCheck("typeOneHighConicity", "4, Fig. 13", r"Type 1 ($s_1$--$s_3$): at 350\,km/h the stability "
                         r"decreases as conicity grows beyond normal; it needs a small conicity.",
                         r"hunting $\zeta$ at 350\,km/h, $\lambda_e$ 0.17 $\to$ 0.30: " + ", ".join(
                             rf"$s_{s[1:]}$ {fmt(z_at(s, 0.17), 3)} $\to$ {fmt(z_at(s, 0.30), 3)}" for s in t1) + ".",
                         _grade(len(ok1), len(t1))))
    t2 = [s for s in TYPE2 if s in conicity_loci]
    ok2 = [s for s in t2 if z_at(s, 0.30) < z_at(s, 0.17)]
    out.append(RuleCheck("typeTwoHighConicity", "4, Fig. 13", r"Type 2 ($s_5$, $s_6$): stability increases with "
                         r"conicity at larger conicity; it needs a larger conicity.",
                         r"hunting $\zeta$ at 350\,km/h, $\lambda_e$ 0.17 $\to$ 0.30: " + ", ".join(
                             rf"$s_{s[1:]}$ {fmt(z_at(s, 0.17), 3)} $\to$ {fmt(z_at(s, 0.30), 3)}" for s in t2)
                         + r"; most stable conicity Type 1 " + ", ".join(fmt(turn.get(s, math.nan), 2) for s in TYPE1)
                         + ", Type 2 " + ", ".join(fmt(turn.get(s, math.nan), 2) for s in TYPE2) + ".",
                         _grade(len(ok2), len(t2))))
    v = np.asarray(map_speeds, float)
    lam_ = np.asarray(map_conicities, float)
    i_lo, i_05 = 0, int(np.argmin(np.abs(lam_ - 0.05)))
    worse, total = 0, 0
    narrower = 0
    i_30 = int(np.argmin(np.abs(lam_ - 0.30)))
    for s, z in maps.items():
        z = np.asarray(z, float)
        worse += int(np.sum(z[:, i_lo] > z[:, i_05]))
        total += len(v)
        narrower += int(np.ptp(z[:, i_05]) < np.ptp(z[:, i_30]))
    out.append(RuleCheck("tooSmallConicity", "4, Fig. 13", r"Whatever the set, stability worsens when the conicity "
                         r"is too small.",
                         rf"$\zeta(\lambda_e = {fmt(lam_[i_lo], 2)}) > \zeta(\lambda_e = {fmt(lam_[i_05], 2)})$ in {worse} of "
                         f"{total} (set, speed) points of the maps (partly: $\\geq$ half).",
                         REPRODUCED if worse == total else PARTLY if worse >= total / 2 else NOT))
    out.append(RuleCheck("speedEffectLowConicity", "4, Fig. 13", r"Speed affects the stability less at low conicity "
                         r"than at high conicity.",
                         rf"range of $\zeta$ over {fmt(v[0], 0)}--{fmt(v[-1], 0)}\,km/h smaller at $\lambda_e$ = "
                         rf"{fmt(lam_[i_05], 2)} than at {fmt(lam_[i_30], 2)} for {narrower} of {len(maps)} sets.",
                         _grade(narrower, len(maps))))
    return out


# =============================================================================== model tables
def modes_frame(m) -> pd.DataFrame:
    """A :class:`robusthunt.modes.Modes` as a table: freq_hz, zeta, real, imag, shares, hunting."""
    from .model import GROUPS
    df = pd.DataFrame({"freq_hz": m.freq_hz, "zeta": m.zeta, "real": m.s.real, "imag": m.s.imag})
    for j, g in enumerate(GROUPS):
        df[f"share_{g}"] = m.shares[:, j]
    df["hunting"] = np.arange(len(df)) == m.hunting
    return df


def modes_tex(table: pd.DataFrame, design, speed_kmh: float, conicity: float) -> str:
    """The modes of one design with their kinetic-energy shares (notebook 01)."""
    rows = []
    for _, r in table.iterrows():
        rows.append([fmt(r["freq_hz"], 2), fmt(r["zeta"], 3), fmt(r["share_wheelset"], 2), fmt(r["share_frame"], 2),
                     fmt(r["share_carbody"], 2), r"\textbf{hunting}" if r["hunting"] else ""])
    d = ", ".join(f"{x:g}" for x in design)
    return latex_table(["$f$ (Hz)", r"$\zeta$", "wheelsets", "frames", "carbody", ""], rows, "rrrrrl",
                       caption=rf"Oscillatory modes below 30\,Hz of the nominal design ({d}) at "
                       rf"{fmt(speed_kmh, 0)}\,km/h and $\lambda_e$ = {fmt(conicity, 2)}: damped frequency, $\zeta$, "
                       "and the kinetic-energy share of each body group.", label="tab:modes", size=r"\footnotesize")


def model_assumptions_tex() -> str:
    """Every modelling choice that is not in the paper, besides the vehicle's [assumed]
    values: how printed values are used, the hunting-mode rule, the index settings."""
    import tomllib

    from .indices import load_index_settings
    from .modes import load_hunting_rule
    notes = tomllib.loads(paths.VEHICLE.read_text(encoding="utf-8")).get("notes", {})
    rule = load_hunting_rule()
    st = load_index_settings()
    rows = [[tex_escape(f"vehicle note: {k}"), tex_escape(v)] for k, v in notes.items()]
    rows += [
        ["hunting-mode rule", rf"Among oscillatory modes with {fmt(rule.f_min_hz, 1)}\,Hz $\leq f \leq$ "
         rf"{fmt(rule.f_max_hz, 1)}\,Hz whose wheelset kinetic-energy share is $\geq$ {fmt(rule.min_wheelset_share, 2)}, "
         r"the hunting mode is the least damped one (largest $\zeta$); none: $\zeta$ undefined (data/hunting\_rule.toml)."],
        [r"$\mathrm{std}(\zeta_{par})$", rf"{st.n_par} perturbed designs, each of the six parameters times an independent factor "
         rf"U({fmt(1 - st.relative_range, 2)}, {fmt(1 + st.relative_range, 2)}); the same factors (seed {st.seed}) for every "
         rf"design; ddof = {st.ddof_par}."],
        [r"$\mathrm{std}(\zeta_\lambda)$", rf"{st.n_conicities} evenly spaced conicities {fmt(st.conicity_min, 2)}--"
         rf"{fmt(st.conicity_max, 2)} at the speed of Table 1; ddof = {st.ddof_lambda}."],
        ["Fig. 11 conicity", r"The paper does not state the conicity of the speed root loci; we use the normal "
         r"conicity of Table 1 (notebook 04, parameter locus\_conicity)."],
        ["Fig. 13 ranges", r"The paper does not state the speed and conicity ranges of its contour maps; notebook 04's "
         r"parameters map\_* set them."],
        ["typical sets", r"$s_1$--$s_6$ are the published parameter values of Table 3, not designs of our own search."],
    ]
    return latex_table(["Item", "Assumption"], rows, r"p{0.2\linewidth} p{0.74\linewidth}",
                       caption="Modelling and analysis choices the paper leaves open.", label="tab:assumptions",
                       long=True, size=r"\footnotesize")


def polylines_tex(poly: pd.DataFrame, top: int = 10) -> str:
    """The most frequent discrete polylines of the passing designs (Fig. 3b)."""
    head = ["Rank"] + [PARAM_TEX[c] for c in units.DESIGN_COLUMNS] + ["Count", r"Share (\%)"]
    rows = [[str(i + 1)] + [str(int(r[c])) for c in units.DESIGN_COLUMNS] + [fmt(int(r["count"])), fmt(100 * r["share"], 1)]
            for i, (_, r) in enumerate(poly.head(top).iterrows())]
    if not rows:
        rows = [["--"] + ["--"] * 6 + ["0", "--"]]
    return latex_table(head, rows, "r" + "c" * 6 + "rr",
                       caption=f"The {min(top, len(poly))} most frequent discrete polylines (interval numbers 1--5 of "
                       f"Table 2) among the passing designs; {len(poly)} distinct polylines in all.",
                       label="tab:polylines", size=r"\footnotesize")


def critical_speeds_tex(crit: pd.DataFrame) -> str:
    """Critical speeds [km/h] of the typical sets: columns (conicity, 'hunting'|'any')."""
    lams = sorted({c[0] for c in crit.columns})
    head1 = [""] + [rf"\multicolumn{{2}}{{c}}{{$\lambda_e$ = {fmt(l, 2)}}}" for l in lams]
    head2 = ["Set"] + ["hunting", "any mode"] * len(lams)

    def cell(x):
        return r"$>$\,800" if math.isinf(x) else fmt(x, 0)

    rows = [[rf"$s_{{{str(s).lstrip('s')}}}$"] + [cell(crit.loc[s, (l, m)]) for l in lams for m in ("hunting", "any")]
            for s in crit.index]
    return latex_table([head1, head2], rows, "l" + "rr" * len(lams),
                       caption=r"Linear critical speeds (km/h) of the typical sets: the lowest speed at which the "
                       r"hunting mode, or any mode, becomes unstable (scanned 20--800\,km/h).",
                       label="tab:critical", size=r"\footnotesize")
