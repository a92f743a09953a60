"""The claims registry: every statement about agreement in the abstract and the Conclusions, generated
from the verdicts it rests on.

A *claim* is a macro of ``generated/numbers-claims.json`` (fragment ``claims`` of
:func:`robusthunt.paper.latex.update_numbers`) whose text is a whole clause: its numbers *and*
its qualifier words ("predictive" / "not shown predictive", "passes" / "fails", "reproduced",
"within the fit's own tolerance", "more closely" / "less closely" ...) are chosen here from the
verdicts, so that a result that flips changes the words of the manuscript with it.  Nothing
in a claim assumes today's values: each is a function of :class:`ClaimInputs`, which
:func:`robusthunt.paper.claims_files.load_inputs` reads from the generated results when the paper
is rendered:

* the default model's identification (``data/generated/<model>/identification.json``): its
  Table 3 values against the published ones, at the fit's own tolerance (the ``tolerance`` of
  each ``table3`` fact of ``data/evidence.toml``, in units of ``loss_scale``) and at the
  report's wider one (``[table3]`` of ``data/verdict_criteria.toml``), its in-sample and
  unfitted MAE, the per-index prediction report
  (:func:`robusthunt.identification.acceptance.prediction_report`), the typical sets' verdicts
  and their misses (:func:`robusthunt.identification.acceptance.misses`);
* the first identification (``data/generated/identified/identification.json``) and its rule's
  population report (``population_report.json``: frame picks);
* the families report of the default model (``families_report.json``,
  :func:`robusthunt.forensics.families.family_check`): the population check of the rule by the
  independent classification;
* the notebooks' verdict counts of the matching rules, statements and single-index counts
  (fragments ``numbers-03.json`` and ``numbers-04.json``, written by
  :func:`robusthunt.analysis.verdicts.verdict_counts` and :func:`~robusthunt.analysis.verdicts.count_rows`).

:data:`REGISTRY` names each claim, the verdict it comes from and the macros it supersedes
(which the abstract and the Conclusions may then not use bare; ``tests/test_claims.py``).
:func:`robusthunt.paper.claims_check.check_text` is the checker: it reports every number,
spelled-out count and qualifier word typed by hand in the abstract and the Conclusions of
``paper/main.tex``.

Notebook 04 writes the fragment after its own (:func:`robusthunt.paper.claims_files.write`);
``python -m robusthunt.cli.claims --write paper/generated`` rewrites it from the files already there.
"""
from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from .. import names
from ..analysis import verdicts
from ..identification import acceptance
from ..names import INDEX_NAMES
from . import latex
from .claims_rule import share_origin as _share_origin
from .claims_rule import share_origin_short as _share_origin_short

SECTION = "claims"
"""The fragment's name: ``generated/numbers-claims.json``."""


@dataclasses.dataclass(frozen=True)
class ClaimInputs:
    """What the claims are computed from (:func:`robusthunt.paper.claims_files.load_inputs` reads it
    from the generated results).

    Parameters
    ----------
    ident : Mapping
        The default model's identification result (``sets``, ``published``, ``predicted``,
        ``cv_predicted``, ``prior_predicted``, ``mae``, ``prior_mae``, ``cv_mae``, ``verdicts``).
    fit_tol : array_like, shape (n_sets, n_indices)
        The fit's own tolerance of each published Table 3 value, dimensionless (the ``tolerance`` of
        the ``table3`` facts of ``data/evidence.toml``).
    report_tol : Mapping[str, float]
        The report's tolerance per index (``[table3]`` of ``data/verdict_criteria.toml``).
    misses : Sequence[float]
        How far beyond its bound each miss of Table 1 or of a set's own condition lies, dimensionless.
    prediction_criteria : Mapping
        ``min_sets_beating_unfitted`` (``[prediction_report]``) and ``cv_ratio_max`` (``[acceptance]``).
    earlier : Mapping
        The first identification's result (same keys as ``ident``, ``chosen``).
    earlier_population : Mapping
        Its rule's population report: ``frame_picks``, ``n_evaluations``.
    families : Mapping
        The families report of the default model: ``checks`` (``default``, ``share_only``:
        :func:`robusthunt.forensics.families.family_check`), ``switching``, ``n_designs``.
    low_picks, norm_picks : Mapping[str, float]
        The shares of the default rule's picks in each family at Table 1's conditions of ζ_low and
        ζ_norm (:func:`robusthunt.paper.families_tables.condition`).
    rule_share : float
        The default rule's ``min_wheelset_share``.
    rule_counts : Mapping[str, Mapping[str, int]]
        ``search`` (Section 3's matching rules) and ``sets`` (Section 4's statements): verdict → count.
    counts : Sequence[Mapping]
        The three single-index counts: ``word`` (First, ...), ``ratio`` (LaTeX text) and ``verdict``.
    rule_derived : bool, default False
        The default rule file holds the generated derivation of the model before its fit, and that
        derivation's key is the current one (:func:`robusthunt.paper.claims_files.rule_is_derived`).
    """

    ident: Mapping
    fit_tol: Any
    report_tol: Mapping[str, float]
    misses: Sequence[float]
    prediction_criteria: Mapping
    earlier: Mapping
    earlier_population: Mapping
    families: Mapping
    low_picks: Mapping[str, float]
    norm_picks: Mapping[str, float]
    rule_share: float
    rule_counts: Mapping[str, Mapping[str, int]]
    counts: Sequence[Mapping]
    rule_derived: bool = False


@dataclasses.dataclass(frozen=True)
class Claim:
    """One claim: a macro whose text is a clause generated from a verdict.

    Parameters
    ----------
    macro : str
        Its macro name (letters only).
    verdict : str
        The verdict or figure it comes from, in words (for the reader of the registry and the tests).
    render : Callable[[ClaimInputs], str]
        Its LaTeX text.
    supersedes : tuple of str
        The macros of other fragments it replaces in the abstract and the Conclusions.
    """

    macro: str
    verdict: str
    render: Callable[[ClaimInputs], str]
    supersedes: tuple[str, ...] = ()


# ------------------------------------------------------------------------- language helpers
def series(items: Sequence[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``.

    Parameters
    ----------
    items : sequence of str
        The items.

    Returns
    -------
    str
        The items joined as a list in prose (empty for none).
    """
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1] if items else ""


def _n(x: int) -> str:
    return latex.fmt(int(x))


def _tex_sets(sets: Sequence[str]) -> str:
    return series([f"$s_{s[1:]}$" for s in sets])


def verdict_summary(counts: Mapping[str, int], join: str = " and ") -> str:
    """``k reproduced, m partly and n not`` from verdict counts.

    Parameters
    ----------
    counts : Mapping[str, int]
        Verdict → count (:func:`robusthunt.analysis.verdicts.verdict_counts`).
    join : str, default " and "
        Between the last two.

    Returns
    -------
    str
        The three counts with their verdict words (:data:`robusthunt.analysis.verdicts.REPRODUCED`, ...).
    """
    return (f"{_n(counts[verdicts.REPRODUCED])} {verdicts.REPRODUCED}, {_n(counts[verdicts.PARTLY])} "
            f"{verdicts.PARTLY}{join}{_n(counts[verdicts.NOT])} not")


# ------------------------------------------------------------------------- Table 3
def table3_deviations(inputs: ClaimInputs) -> list[dict]:
    """Each published Table 3 value against the default model's, with both tolerances.

    Parameters
    ----------
    inputs : ClaimInputs
        The claims' inputs.

    Returns
    -------
    list of dict
        ``set``, ``index``, ``deviation`` (``abs(ours - published)``), ``fit_tol``, ``within_fit``
        and ``verdict`` (at the report's tolerance), one per published value.
    """
    r = inputs.ident
    pub, pred, tol = (np.asarray(x, float) for x in (r["published"], r["predicted"], inputs.fit_tol))
    rows = []
    for i, s in enumerate(r["sets"]):
        for j, name in enumerate(INDEX_NAMES):
            if not np.isfinite(pub[i, j]):
                continue
            d = abs(pred[i, j] - pub[i, j])
            rows.append({"set": str(s), "index": name, "deviation": float(d), "fit_tol": float(tol[i, j]),
                         "within_fit": bool(d <= tol[i, j] + 1e-12),
                         "verdict": verdicts.value_verdict(pred[i, j], pub[i, j], inputs.report_tol[name])})
    return rows


def _fit_tol_text(rows: Sequence[dict]) -> str:
    tols = sorted({r["fit_tol"] for r in rows})
    return series([rf"$\pm${latex.fmt(t, 3)}" for t in tols])


def _table3_fit(inputs: ClaimInputs) -> str:
    """How many published Table 3 values lie within the fit's own tolerance, and the largest deviation."""
    rows = table3_deviations(inputs)
    k, n = sum(r["within_fit"] for r in rows), len(rows)
    worst = max(rows, key=lambda r: r["deviation"])
    where = f"{latex.fmt(worst['deviation'], 3)} in {names.INDEX_TEX[worst['index']]} of {_tex_sets([worst['set']])}"
    head = (f"all {_n(n)} published index values of the typical sets lie" if k == n else
            f"{_n(k)} of the {_n(n)} published index values of the typical sets lie")
    return f"{head} within the fit's own tolerance of {_fit_tol_text(rows)} (the largest deviation: {where})"


def _table3_report(inputs: ClaimInputs) -> str:
    """The same values at the report's wider tolerance: reproduced, partly, not."""
    rows = table3_deviations(inputs)
    vc = verdicts.verdict_counts(r["verdict"] for r in rows)
    tol = inputs.report_tol
    by = {}
    for name in INDEX_NAMES:
        by.setdefault(tol[name], []).append(names.INDEX_TEX[name])
    wide = "; ".join(rf"$\pm${latex.fmt(t, 2)} in {series(idx)}" for t, idx in by.items())
    return f"at the report's wider tolerance ({wide}), {verdict_summary(vc)}"


# ------------------------------------------------------------------------- identification
def _report(result: Mapping, inputs: ClaimInputs) -> dict:
    c = inputs.prediction_criteria
    return acceptance.prediction_report(result, {"min_sets_beating_unfitted": c["min_sets_beating_unfitted"]},
                                        c["cv_ratio_max"])


def predictive_words(report: Mapping[str, Mapping], subject: str = "the fit") -> str:
    """The prediction verdicts as a clause: shown predictive for which indices, not shown for which.

    Parameters
    ----------
    report : Mapping
        :func:`robusthunt.identification.acceptance.prediction_report`.
    subject : str, default "the fit"
        The clause's subject.

    Returns
    -------
    str
        ``the fit is shown predictive for every index`` / ``... for X and not shown predictive
        for Y`` / ``the fit is not shown predictive for any index``.
    """
    yes = [names.INDEX_TEX[n] for n, r in report.items() if r["verdict"] == "predictive"]
    no = [names.INDEX_TEX[n] for n, r in report.items() if r["verdict"] != "predictive"]
    if not no:
        return f"{subject} is shown predictive for every index"
    if not yes:
        return f"{subject} is not shown predictive for any index"
    return f"{subject} is shown predictive for {series(yes)} and not shown predictive for {series(no)}"


def _predictive(inputs: ClaimInputs) -> str:
    """The default model's prediction verdict per index (leave one set out)."""
    return predictive_words(_report(inputs.ident, inputs))


def _predictive_criterion(inputs: ClaimInputs) -> str:
    """The criterion of the prediction verdict, with its bounds."""
    c = inputs.prediction_criteria
    n_sets = len(inputs.ident["sets"])
    return (f"an index is predictive when its left-out error is within {latex.fmt(c['cv_ratio_max'], 1)} times the "
            f"in-sample error, no worse than the unfitted model's, below the naive predictor's, and better than the "
            f"unfitted model's in at least {_n(c['min_sets_beating_unfitted'])} of the {_n(n_sets)} sets")


def _mae_change(inputs: ClaimInputs) -> str:
    """Table 3's MAE, unfitted → identified, with the verb chosen from the comparison."""
    r = inputs.ident
    lower = [n for n in INDEX_NAMES if r["mae"][n] < r["prior_mae"][n]]
    before = series([latex.fmt(r["prior_mae"][n], 3) for n in INDEX_NAMES])
    after = series([latex.fmt(r["mae"][n], 3) for n in INDEX_NAMES])
    what = r"the mean absolute error of Table~\ref{tab:sets}"
    if len(lower) == len(INDEX_NAMES):
        return f"cuts {what} for each index, from {before} (unfitted) to {after}"
    rest = [names.INDEX_TEX[n] for n in INDEX_NAMES if n not in lower]
    low = f"lower for {series([names.INDEX_TEX[n] for n in lower])}, " if lower else ""
    return f"changes {what} from {before} (unfitted) to {after} ({low}not lower for {series(rest)})"


def _sets_verdicts(inputs: ClaimInputs) -> str:
    """The typical sets against Table 1 and their own condition, and how far the misses lie."""
    r = inputs.ident
    sets = [str(s) for s in r["sets"]]
    n = len(sets)
    passes, meets = r["verdicts"]["passes_table1"], r["verdicts"]["meets_condition"]

    def part(ok: Sequence[bool], verb: str, note: str = "") -> str:
        bad = [s for s, good in zip(sets, ok) if not good]
        notes = [f"failing: {_tex_sets(bad)}"] * bool(bad) + [note] * bool(note)
        head = f"all {_n(n)} {verb}" if not bad else f"{_n(n - len(bad))} of the {_n(n)} {verb}"
        return head + (f" ({'; '.join(notes)})" if notes else "")

    both = sum(bool(a) and bool(b) for a, b in zip(passes, meets))
    text = (part(passes, "typical sets pass the paper's thresholds") + " and "
            + part(meets, "lie in the range of their own single-index condition",
                   rf"{_n(both)} if a set must pass Table~\ref{{tab:indices}} as well, as the paper's conditions are "
                   "applied to passing designs"))
    if len(inputs.misses) == 1:
        text += f"; its one miss lies {latex.fmt(inputs.misses[0], 4)} beyond its bound"
    elif inputs.misses:
        text += (f"; each of the {_n(len(inputs.misses))} misses lies at most "
                 f"{latex.fmt(max(inputs.misses), 4)} beyond its bound")
    return text


def _pct(x: float) -> str:
    return latex.fmt(100.0 * float(x), 0) + r"\,\%"


def _family(shares: Mapping[str, float]) -> str:
    c, b = shares.get("carbody_hunting", 0.0), shares.get("bogie_hunting", 0.0)
    if c == 1.0 or b == 1.0:
        return f"follows {'carbody' if c == 1.0 else 'bogie'} hunting ({_pct(1.0)} of the picks)"
    return f"mixes carbody ({_pct(c)} of the picks) and bogie hunting ({_pct(b)})"


def _families(inputs: ClaimInputs) -> str:
    """Which mode family each index follows (the independent classification of the default rule's picks)."""
    sw = inputs.families["switching"]["default"]
    return (f"{names.INDEX_TEX['zeta_low']} {_family(inputs.low_picks)}, {names.INDEX_TEX['zeta_norm']} "
            f"{_family(inputs.norm_picks)}, and {_n(sw['carbody_bogie'])} designs "
            f"({_pct(sw['carbody_bogie'] / sw['n_designs'])}) switch family across the conicities of "
            f"{names.INDEX_TEX['std_lambda']}")


def _mixing(inputs: ClaimInputs) -> str:
    """The indices that mix carbody and bogie hunting, for the Conclusions."""
    mixed = [names.INDEX_TEX[n] for n, p in (("zeta_low", inputs.low_picks), ("zeta_norm", inputs.norm_picks))
             if 0.0 < p.get("carbody_hunting", 0.0) < 1.0 and p.get("bogie_hunting", 0.0) > 0.0]
    if inputs.families["switching"]["default"]["carbody_bogie"] > 0:
        mixed.append(names.INDEX_TEX["std_lambda"])
    if not mixed:
        return "no index mixes carbody and bogie hunting"
    return f"{series(mixed)} {'mixes' if len(mixed) == 1 else 'mix'} carbody and bogie hunting"


def _population(inputs: ClaimInputs) -> str:
    """The rule's population check by the independent classification: passes or fails, and how many picks."""
    chk = inputs.families["checks"]
    d, s = chk["default"], chk["share_only"]
    n = _n(d["n_evaluations"])
    found = ("no non-hunting pick of this rule" if d["non_hunting"] == 0
             else f"{_n(d['non_hunting'])} non-hunting picks of this rule")
    verdict = "passes" if d["passes"] else "fails"
    return (f"{found} in {n} evaluations (the rule {verdict} the population check, which allows "
            f"{_n(d['max_non_hunting_picks'])}; {_n(s['non_hunting'])} for a rule on the wheelset share alone)")


def _population_short(inputs: ClaimInputs) -> str:
    """:func:`population` for the Conclusions: the count and the verdict."""
    d = inputs.families["checks"]["default"]
    found = "no non-hunting pick" if d["non_hunting"] == 0 else f"{_n(d['non_hunting'])} non-hunting picks"
    return (f"{found} in {_n(d['n_evaluations'])} evaluations, so that the rule "
            f"{'passes' if d['passes'] else 'fails'} the population check")


def _closer(inputs: ClaimInputs) -> str:
    a, b = inputs.earlier["mae"], inputs.ident["mae"]
    closer = [n for n in INDEX_NAMES if a[n] < b[n]]
    if len(closer) == len(INDEX_NAMES):
        return "more closely"
    if not closer:
        return "less closely"
    return f"more closely in {series([names.INDEX_TEX[n] for n in closer])} only"


def _frame_picks(inputs: ClaimInputs) -> str:
    p = inputs.earlier_population
    if p["frame_picks"] == 0:
        return f"its rule picks no frame mode in {_n(p['n_evaluations'])} evaluations"
    return (f"its rule reports bogie-frame modes as hunting in {_n(p['frame_picks'])} of "
            f"{_n(p['n_evaluations'])} evaluations")


def _earlier(inputs: ClaimInputs) -> str:
    """The first identification: how closely it fits Table 3, its rule's frame picks, its prediction verdict."""
    return (rf"fitted Table~\ref{{tab:sets}} {_closer(inputs)}, but {_frame_picks(inputs)} and "
            f"{predictive_words(_report(inputs.earlier, inputs), 'its fit')}")


# ------------------------------------------------------------------------- the search's verdicts
def _rules_report(inputs: ClaimInputs) -> str:
    """The matching rules and statements: reproduced, partly, not (search-based + set-based)."""
    a, b = inputs.rule_counts["search"], inputs.rule_counts["sets"]
    return (f"{_n(a[verdicts.REPRODUCED])} + {_n(b[verdicts.REPRODUCED])} are {verdicts.REPRODUCED}, "
            f"{_n(a[verdicts.PARTLY])} + {_n(b[verdicts.PARTLY])} {verdicts.PARTLY} and "
            f"{_n(a[verdicts.NOT])} + {_n(b[verdicts.NOT])} not (search-based + set-based)")


def _rules_hold(inputs: ClaimInputs) -> str:
    """The matching rules and statements that hold in our data, of how many."""
    a, b = inputs.rule_counts["search"], inputs.rule_counts["sets"]
    return (rf"{_n(a[verdicts.REPRODUCED])} of {_n(sum(a.values()))} matching rules of Section~\ref{{sec:rules}} "
            rf"and {_n(b[verdicts.REPRODUCED])} of {_n(sum(b.values()))} statements of "
            r"Section~\ref{sec:stability} and of the paper's conclusions are " + verdicts.REPRODUCED)


def _counts_verdict(inputs: ClaimInputs) -> str:
    """The three single-index counts: the ratios to the paper's and their verdicts."""
    vc = verdicts.verdict_counts(c["verdict"] for c in inputs.counts)
    ratios = series([c["ratio"] for c in inputs.counts])
    return f"per design drawn, {ratios} times the paper's counts ({verdict_summary(vc)})"


def _counts_far(inputs: ClaimInputs) -> str:
    """The three counts in the Conclusions: far from, like, or partly like the paper's."""
    vc = verdicts.verdict_counts(c["verdict"] for c in inputs.counts)
    n = len(inputs.counts)
    ratios = "ratios " + series([c["ratio"] for c in inputs.counts])
    if vc[verdicts.NOT] == n:
        return f"remain far from the paper's ({ratios}; none of the {_n(n)} {verdicts.REPRODUCED})"
    if vc[verdicts.REPRODUCED] == n:
        return f"are {verdicts.REPRODUCED} ({ratios}; all {_n(n)})"
    return f"are in part like the paper's ({ratios}; {verdict_summary(vc)})"


def _verdict_not(inputs: ClaimInputs) -> str:
    """The word of the negative verdict, as the report prints it."""
    return verdicts.NOT


#: every claim of the abstract and the Conclusions
REGISTRY: dict[str, Claim] = {c.macro: c for c in (
    Claim("claimTableThreeFit", "Table 3 of the default model's identification against the published values, "
          "at the fit's own tolerance (data/evidence.toml)", _table3_fit,
          ("physWithinFitTol", "physNFitValues", "physFitTol")),
    Claim("claimTableThreeReport", "the same values at the report's tolerance (analysis.verdicts.value_verdict, "
          "[table3] of data/verdict_criteria.toml)", _table3_report,
          ("nValuesReproduced", "nValuesPartly", "nValuesNot")),
    Claim("claimPredictive", "acceptance.prediction_report of the default model (per index)", _predictive,
          ("physCvVerdict", "physNotPredictive", "physNNotPredictive")),
    Claim("claimPredictiveCriterion", "the bounds of acceptance.prediction_report ([acceptance], [prediction_report] "
          "of data/evidence.toml)", _predictive_criterion, ("identCvRatioMax",)),
    Claim("claimMaeChange", "in-sample against unfitted Table 3 MAE of the default model", _mae_change,
          tuple(latex.macro_key(p, n) for p in ("physMae", "physPriorMae") for n in INDEX_NAMES)),
    Claim("claimSets", "the typical sets' verdicts (Table 1, own condition) and misses of the default model",
          _sets_verdicts, ("physSetsPassing", "physSetsFailing", "physSetsCondition", "physSetsConditionFailing",
                          "physMissesN", "physMissMax", "fxSetsOwn")),
    Claim("claimShareOrigin", "the default rule against its generated derivation and the first identification's "
                              "fitted wheelset share",
          _share_origin, ("identShare",)),
    Claim("claimShareOriginShort", "the same, for the Conclusions", _share_origin_short, ()),
    Claim("claimFamilies", "the families report: the family of the default rule's picks at Table 1's conditions "
          "and the designs that switch", _families,
          ("famLowCarbodyPct", "famNormCarbodyPct", "famNormBogiePct", "famSwitching", "famSwitchingPct")),
    Claim("claimMixing", "the same report: the indices that mix carbody and bogie hunting", _mixing, ()),
    Claim("claimPopulation", "forensics.families.family_check of the default rule (families report)", _population,
          ("famNonHuntingDefault", "famNonHuntingShareOnly")),
    Claim("claimPopulationShort", "the same check, for the Conclusions", _population_short, ()),
    Claim("claimEarlier", "the first identification: Table 3 MAE against the default model's, its rule's frame "
          "picks (population report), acceptance.prediction_report", _earlier,
          ("identNotPredictive", "identNNotPredictive", "physFramePicksIdentified", "physEvaluationsIdentified")),
    Claim("claimRules", "verdict counts of the matching rules (notebook 03) and statements (notebook 04)",
          _rules_report, tuple(f"nRules{g}{v}" for g in ("Search", "Sets") for v in ("Reproduced", "Partly", "Not"))),
    Claim("claimRulesHold", "the same counts, for the Conclusions", _rules_hold, ("nRulesSearch", "nRulesSets")),
    Claim("claimCounts", "analysis.verdicts.count_rows of the three single-index counts (notebook 03)", _counts_verdict,
          tuple(f"count{p}{w}" for p in ("Ratio", "Verdict") for w in ("First", "Second", "Third"))),
    Claim("claimCountsFar", "the same verdicts, for the Conclusions", _counts_far, ()),
    Claim("claimVerdictNot", "the report's negative verdict word (analysis.verdicts.NOT)", _verdict_not, ()),
)}


def macros(inputs: ClaimInputs) -> dict[str, str]:
    """Every claim's text.

    Parameters
    ----------
    inputs : ClaimInputs
        The claims' inputs.

    Returns
    -------
    dict
        Macro name → LaTeX text.
    """
    return {name: claim.render(inputs) for name, claim in REGISTRY.items()}
