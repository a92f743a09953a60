"""The families population report: derive the thresholds, compare the rules, write the files.

:func:`main` (``python -c "from robusthunt.forensics.families_report import main; main()"``;
no command-line entry yet) computes, over the population of
``data/families.toml`` (:mod:`robusthunt.forensics.families`):

* the tree's thresholds, derived from the population (:func:`robusthunt.analysis.families.derive_thresholds`),
  written with their record to ``data/generated/physical/family_thresholds.json``;
* per index condition, the family shares of the picks of the share-only rule, the model's
  rule and the classification rule, and how often they agree;
* the designs that switch family across the std(ζ_λ) grid, per rule;
* the picks that change when each rule value moves over its plausible range;
* the population check of each rule (:func:`robusthunt.forensics.families.family_check`);

into ``data/generated/physical/families_report.json`` and a summary
``data/generated/physical/families_report.md``.  Both files
carry a key of the values they depend on (vehicle values, design values, conditions, the
derivation inputs and the rule), never of file bytes.
"""
from __future__ import annotations

import dataclasses
import json
import sys
import time
from pathlib import Path

import numpy as np

from .. import paths
from ..analysis import families as fam
from ..analysis import models
from ..key import artefact_key, canonical
from ..model import eigen
from ..search.population import load_population
from ..store import jsonable, write_text_atomic
from . import families as ff

REPORT = paths.generated(paths.DEFAULT_MODEL) / "families_report.json"
SUMMARY = paths.generated(paths.DEFAULT_MODEL) / "families_report.md"


def report_key(setup: models.Setup, designs: np.ndarray, conds, spec: fam.FamilySpec,
               rspec: ff.ReportSpec) -> str:
    """Key of the report: the values it depends on.

    Parameters
    ----------
    setup : robusthunt.analysis.models.Setup
        The model (its vehicle values and rule).
    designs : np.ndarray
        The designs, paper units.
    conds : list[tuple[float, float]]
        The conditions.
    spec : robusthunt.analysis.families.FamilySpec
        The derivation inputs.
    rspec : robusthunt.forensics.families.ReportSpec
        The report's inputs.

    Returns
    -------
    str
        16 hexadecimal digits.
    """
    return artefact_key("families", {"vehicle": setup.vehicle, "rule": setup.rule,
                                     "designs": np.asarray(designs, float), "conditions": conds, "spec": spec,
                                     "ranges": [rspec.n_points, list(rspec.f_min_range)],
                                     "check": rspec.max_non_hunting_picks, "solver": eigen.DEFAULT_SOLVER})


def _shares(pf_row: np.ndarray) -> dict:
    n = len(pf_row)
    return {f: round(float(np.sum(pf_row == f)) / n, 4) for f in (*fam.FAMILIES, ff.NO_PICK)}


def _pick_stats(table, picks_row: np.ndarray, pf_row: np.ndarray) -> dict:
    """Per family of a rule's picks at one condition: count, 5/50/95 % quantiles of f [Hz] and e_w, median ζ."""
    out = {}
    for f in fam.HUNTING + ("frame", "other"):
        rows = picks_row[pf_row == f]
        if len(rows):
            fr_, ew = table["freq_hz"].to_numpy()[rows], table["e_w"].to_numpy()[rows]
            out[f] = {"n": int(len(rows)), "freq_hz": np.percentile(fr_, [5, 50, 95]).round(3).tolist(),
                      "e_w": np.percentile(ew, [5, 50, 95]).round(4).tolist(),
                      "zeta_median": float(np.median(table["zeta"].to_numpy()[rows]))}
    return out


def _family_medians(table, families) -> dict:
    out = {}
    for f in fam.FAMILIES:
        t = table.loc[families == f]
        out[f] = {"n_modes": int(len(t)), **{c: float(np.nanmedian(t[c])) if len(t) else None
                                             for c in ("freq_hz", "zeta", "e_w", "e_f", "e_c", "kinematic_ratio",
                                                       "klingel_ratio", "zeta_creep", "frame_relative")}}
    return out


def _differences(table, families, conds, a: np.ndarray, b: np.ndarray, limit: int = 50) -> list[dict]:
    """The evaluations where two rules pick different modes (at most ``limit``), with both modes."""
    out = []
    cols = ("freq_hz", "zeta", "e_w", "e_f", "e_c", "frame_relative")
    for k, d in np.argwhere(a != b)[:limit]:
        row = {"speed_kmh": conds[k][0], "conicity": conds[k][1], "design": int(d)}
        for tag, p in (("default", a[k, d]), ("classification", b[k, d])):
            row[tag] = ({"family": str(families[p]), **{c: float(table[c].iat[p]) for c in cols}} if p >= 0
                        else {"family": ff.NO_PICK})
        out.append(row)
    return out


def build(setup: models.Setup | None = None, designs: np.ndarray | None = None,
          spec: fam.FamilySpec | None = None, rspec: ff.ReportSpec | None = None,
          thresholds: fam.FamilyThresholds | None = None) -> tuple[dict, dict]:
    """Compute the report (module docstring).

    Parameters
    ----------
    setup : robusthunt.analysis.models.Setup | None, default None
        The model; ``None`` for ``[population] model`` of ``data/families.toml``.
    designs : np.ndarray | None, default None
        Designs, paper units; ``None`` for the first ``n_designs`` of the population file.
    spec : robusthunt.analysis.families.FamilySpec | None, default None
        The derivation inputs; ``None`` for the file's.
    rspec : robusthunt.forensics.families.ReportSpec | None, default None
        The report's inputs; ``None`` for the file's.
    thresholds : robusthunt.analysis.families.FamilyThresholds | None, default None
        Use these instead of deriving them (small test populations).

    Returns
    -------
    derived : dict
        ``key``, ``thresholds`` and the derivation ``record``.
    report : dict
        ``key``, the thresholds, ``families`` (medians per family), ``conditions`` (per
        condition and rule: family shares, agreement), ``switching``, ``ranges``, ``checks``.
    """
    spec = spec or fam.load_spec()
    rspec = rspec or ff.load_report_spec()
    setup = setup or models.load(rspec.model)
    if designs is None:
        designs = load_population(rspec.population).designs[:rspec.n_designs]
    conds = ff.index_conditions(setup)
    t0 = time.perf_counter()
    table = ff.population_modes(designs, conds, setup=setup)
    key = report_key(setup, designs, conds, spec, rspec)
    if thresholds is None:
        thresholds, record = fam.derive_thresholds(table, spec)
    else:
        record = {"given": True}
    derived = {"key": key, "thresholds": dataclasses.asdict(thresholds), "record": record,
               "inputs": {"n_designs": int(len(designs)), "conditions": conds, "n_modes": int(len(table)),
                          "model": setup.name, "steps": [dataclasses.asdict(s) for s in spec.steps]}}
    families = fam.classify(table, thresholds, spec)
    rules = {"share_only": ff.share_only(setup.rule), "default": setup.rule}
    picks = {name: ff.rule_picks(table, r) for name, r in rules.items()}
    picks["classification"] = ff.classification_picks(table, families)
    pf = {name: ff.pick_families(p, families) for name, p in picks.items()}
    per_cond = []
    for k, (kmh, lam) in enumerate(conds):
        row = {"speed_kmh": kmh, "conicity": lam}
        for name in picks:
            row[name] = _shares(pf[name][k])
        row["default_picks"] = _pick_stats(table, picks["default"][k], pf["default"][k])
        row["default_equals_classification"] = int(np.sum(picks["default"][k] == picks["classification"][k]))
        row["share_only_equals_classification"] = int(np.sum(picks["share_only"][k] == picks["classification"][k]))
        row["default_equals_share_only"] = int(np.sum(picks["default"][k] == picks["share_only"][k]))
        per_cond.append(row)
    th = setup.settings
    sw_speed = conds[-1][0]
    switch = {name: ff.switching(pf[name], conds, sw_speed, th.conicities()) for name in picks}
    ranges = ff.plausible_ranges(conds, rspec, setup=setup)
    changes = ff.range_changes(table, setup.rule, ranges, rspec.n_points)
    checks = {name: ff.family_check(p, families, rspec.max_non_hunting_picks) for name, p in picks.items()}
    smoothing = {}
    for factor in (0.5, 2.0):
        try:
            th_f, _ = fam.derive_thresholds(table, spec, bandwidth_factor=factor)
        except fam.FamiliesError as exc:    # at another smoothing a step may find no clear gap: a result
            smoothing[f"{factor:g}"] = {"error": str(exc)}
            continue
        moved = ff.classification_picks(table, fam.classify(table, th_f, spec))
        smoothing[f"{factor:g}"] = {"thresholds": dataclasses.asdict(th_f),
                                    "classification_picks_changed": int(np.sum(moved != picks["classification"]))}
    differ = _differences(table, families, conds, picks["default"], picks["classification"])
    report = {"key": key, "model": setup.name, "rule": canonical(setup.rule),
              "thresholds": dataclasses.asdict(thresholds), "n_designs": int(len(designs)),
              "n_conditions": len(conds), "n_modes": int(len(table)), "families": _family_medians(table, families),
              "smoothing": smoothing, "conditions": per_cond, "default_vs_classification": differ, "switching": switch,
              "ranges": changes, "checks": checks,
              "seconds": round(time.perf_counter() - t0, 1)}
    return jsonable(derived, nonfinite_as_none=True), jsonable(report, nonfinite_as_none=True)


def _pct(x: float) -> str:
    return f"{100 * x:.1f} %"


def markdown(derived: dict, report: dict) -> str:
    """A short summary of the report for quoting.

    Parameters
    ----------
    derived : dict
        The derived thresholds (:func:`build`).
    report : dict
        The report (:func:`build`).

    Returns
    -------
    str
        Markdown text.
    """
    n = report["n_designs"]
    lines = [f"# Mode families over {n:,} random designs (generated by robusthunt.forensics.families_report)", "",
             f"Key `{report['key']}`; model `{report['model']}`, rule {report['rule']}; {report['n_conditions']} "
             f"conditions, {report['n_modes']:,} oscillatory modes; {report['seconds']} s.", "",
             "Definitions (robusthunt/analysis/mode_physics.py): e_w, e_f, e_c = kinetic-energy shares of the "
             "wheelsets, frames, carbody; frame_rel = kinetic energy of the frames' motion relative to rigid bogies "
             "over the mode's; κ = v‖ψ‖/(ω‖y‖) over the four wheelsets (v in m/s, ω = Im s; 1 = Klingel's "
             "kinematic path); ω/ω_k with ω_k = v sqrt(λ/(r0 l0)); ζ_creep = P_c/(2E|s|), the wheel–rail forces' "
             "exact share of ζ from the eigenpair's energy balance (ζ = ζ_creep + ζ_susp). Conditions: ζ_low's and "
             "the 26 std(ζ_λ) conicities at 350 km/h (ζ_norm's 0.17 among them); std(ζ_par)'s perturbed designs "
             "are not included. Counts are over all random designs, not only the Table 1 passers.", "",
             "## Thresholds derived from the population "
             "(antimodes; data/generated/physical/family_thresholds.json)", "",
             "| step | quantity | scale | modes | threshold | left peak | right peak | valley ratio |",
             "|---|---|---|---|---|---|---|---|"]
    for name in fam.STEPS:
        r = derived["record"].get(name)
        if isinstance(r, dict):
            lines.append(f"| {name} | {r['quantity']} | {r['scale']} | {r['n_modes']:,} | {r['threshold']:.4g} | "
                         f"{r['left_peak']:.3g} | {r['right_peak']:.3g} | {r['valley_ratio']:.3f} |")
    lines += ["", "How far the thresholds move with the smoothing (Silverman's bandwidth times 0.5 or 2; reported, "
              "never chosen):", "", "| bandwidth x | " + " | ".join(fam.STEPS) + " | classification picks changed |",
              "|---|" + "---|" * (len(fam.STEPS) + 1)]
    for factor, sm in report["smoothing"].items():
        if "error" in sm:
            lines.append(f"| {factor} | " + " | ".join("–" for _ in fam.STEPS) + f" | no derivation: {sm['error']} |")
            continue
        lines.append(f"| {factor} | " + " | ".join(f"{sm['thresholds'][k]:.4g}" for k in fam.STEPS)
                     + f" | {sm['classification_picks_changed']} of {n * report['n_conditions']:,} |")
    lines += ["", "## Families (medians over all modes of the family)", "",
              "| family | modes | f (Hz) | ζ | e_w | e_f | e_c | κ | ω/ω_k | ζ_creep | frame_rel |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
    for f in fam.FAMILIES:
        m = report["families"][f]
        if m["n_modes"]:
            lines.append(f"| {f} | {m['n_modes']:,} | " + " | ".join(
                f"{m[c]:.3g}" for c in ("freq_hz", "zeta", "e_w", "e_f", "e_c", "kinematic_ratio", "klingel_ratio",
                                        "zeta_creep", "frame_relative")) + " |")
    lines += ["", "## Picks by family, condition by condition (share of designs: carbody / bogie / frame / other "
              "/ none)", "", "| v (km/h) | λ | share-only | default | classification | default = classif. | "
              "share-only = classif. |", "|---|---|---|---|---|---|---|"]

    def cell(s):
        return " / ".join(f"{100 * s[f]:.0f}" for f in (*fam.FAMILIES, ff.NO_PICK))
    for r in report["conditions"]:
        lines.append(f"| {r['speed_kmh']:g} | {r['conicity']:.2f} | {cell(r['share_only'])} | {cell(r['default'])} | "
                     f"{cell(r['classification'])} | {r['default_equals_classification']} | "
                     f"{r['share_only_equals_classification']} |")
    lines += ["", "## The default rule's picks at the two ζ conditions (5 / 50 / 95 % quantiles)", "",
              "| v | λ | family | designs | f (Hz) | e_w | median ζ |", "|---|---|---|---|---|---|---|"]
    for r in report["conditions"][:2]:
        for f, st in r["default_picks"].items():
            lines.append(f"| {r['speed_kmh']:g} | {r['conicity']:.2f} | {f} | {st['n']} | "
                         + " / ".join(f"{x:.2f}" for x in st["freq_hz"]) + " | "
                         + " / ".join(f"{x:.3g}" for x in st["e_w"]) + f" | {st['zeta_median']:.3f} |")
    diff = report["default_vs_classification"]
    lines += ["", f"## Where the default rule and the classification rule differ ({len(diff)} evaluations)", "",
              "| v | λ | design | default: family, f (Hz), ζ, e_w, frame_rel | classification: family, f, ζ, e_w, "
              "frame_rel |", "|---|---|---|---|---|"]

    def mode(m):
        if m["family"] == ff.NO_PICK:
            return ff.NO_PICK
        return (f"{m['family']}, {m['freq_hz']:.2f}, {m['zeta']:.3f}, {m['e_w']:.3g}, "
                f"{m['frame_relative']:.3g}")
    for r in diff:
        lines.append(f"| {r['speed_kmh']:g} | {r['conicity']:.2f} | {r['design']} | {mode(r['default'])} | "
                     f"{mode(r['classification'])} |")
    lines += ["", "## Switching across the std(ζ_λ) conicities (designs)", "",
              "| rule | carbody and bogie picks | family changes between neighbours | a frame/other pick |",
              "|---|---|---|---|"]
    for name, s in report["switching"].items():
        lines.append(f"| {name} | {s['carbody_bogie']} ({_pct(s['carbody_bogie'] / s['n_designs'])}) | "
                     f"{s['any_change']} ({_pct(s['any_change'] / s['n_designs'])}) | {s['non_hunting']} |")
    lines += ["", "## Each rule value over its plausible range (the others at the default)", "",
              "| value | range | picks changed anywhere | changed per point |", "|---|---|---|---|"]
    for field, c in report["ranges"].items():
        lo, hi = c["range"]
        per = ", ".join("—" if x is None else str(x) for x in c["changed"])
        lines.append(f"| {field} | {lo:.4g} – {hi:.4g} | {c['changed_anywhere']:,} of {c['n_evaluations']:,} "
                     f"({_pct(c['changed_anywhere'] / c['n_evaluations'])}) | {per} |")
    lines += ["", "## Population check (picks classified by the tree, not by the rule's thresholds)", "",
              "| rule | frame picks | other picks | no pick | passes |", "|---|---|---|---|---|"]
    for name, c in report["checks"].items():
        lines.append(f"| {name} | {c['counts']['frame']} | {c['counts']['other']} | {c['counts'][ff.NO_PICK]} | "
                     f"{'yes' if c['passes'] else 'NO'} |")
    return "\n".join(lines) + "\n"


def write(derived: dict, report: dict, derived_path: Path | None = None, report_path: Path | None = None,
          summary_path: Path | None = None) -> None:
    """Write the derived thresholds, the report and its summary.

    Parameters
    ----------
    derived : dict
        :func:`build`'s first result.
    report : dict
        :func:`build`'s second result.
    derived_path : Path | None, default None
        ``None`` for :data:`robusthunt.analysis.families.DERIVED`.
    report_path : Path | None, default None
        ``None`` for :data:`REPORT`.
    summary_path : Path | None, default None
        ``None`` for :data:`SUMMARY`.
    """
    head = {"generated_by": "robusthunt.forensics.families_report (do not edit by hand)"}
    texts = [json.dumps({**head, **d}, indent=1, sort_keys=True) + "\n" for d in (derived, report)]
    write_text_atomic(derived_path or fam.DERIVED, texts[0])
    write_text_atomic(report_path or REPORT, texts[1])
    # the summary is rendered from the files' contents, so that it can be re-rendered from them alone
    write_text_atomic(summary_path or SUMMARY, markdown(*(json.loads(t) for t in texts)))


def main(argv: list[str] | None = None) -> int:
    """Build and write the report; ``--designs N`` for fewer designs (a trial, not written).

    Parameters
    ----------
    argv : list[str] | None, default None
        Command-line arguments.

    Returns
    -------
    int
        0.
    """
    argv = sys.argv[1:] if argv is None else argv
    designs = None
    if argv[:1] == ["--designs"]:
        rspec = ff.load_report_spec()
        designs = load_population(rspec.population).designs[:int(argv[1])]
    derived, report = build(designs=designs)
    if designs is None:
        write(derived, report)
    print(markdown(derived, report))
    return 0

