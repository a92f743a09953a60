"""The scorecard: every table, figure, count, rule and statement of the paper, ours beside it.

One row per item of the paper that the reproduction knows of, built from the registries
(nothing is typed here):

* the paper's tables and figures: the outputs registry (:mod:`robusthunt.paper.outputs`;
  ``tableN`` is the paper's Table N, ``figNN_*`` its Fig. NN; a number without a file of
  ours is listed as *not drawn*);
* Table 3 (the 24 values, :func:`robusthunt.analysis.table3.compare`), the typical sets' own
  conditions and the three counts (:func:`robusthunt.analysis.verdicts.count_verdict`,
  ``robusthunt/data/paper/counts.csv``);
* every matching rule and statement of the rule registry (:data:`robusthunt.paper.rules.REGISTRY`),
  with the verdict of its check.

The *role* of each row is the role its facts have in ``data/evidence.toml``: ``fit`` (the
identification may have used it), ``holdout`` (it only judges the result) or ``none`` (no
fact: an input such as Table 1, or a figure no rule refers to).  A figure's verdict
combines those of the rules and counts that cite it.

:func:`build` gives a DataFrame, :func:`latex_tex` the manuscript's table
(``tables/scorecard.tex``), :func:`markdown` the README's; :func:`write` writes both.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path

import pandas as pd

from .. import paths
from ..analysis import verdicts
from ..analysis.designspace import load_design_space
from ..analysis.models import Setup
from ..analysis.thresholds import Thresholds, load_conditions
from ..artefacts import shipped
from ..artefacts.readme import REF_WORDS, aux_numbers, ref_text
from ..identification import evidence
from ..model.setup import load as load_setup
from ..search import discrete, doe, searchsetup
from . import outputs, rules
from .latex import latex_table, tex_escape

NOT_DRAWN = "not drawn"
"""Verdict of a paper figure or table we have no file for."""
NO_VERDICT = "drawn; states no claim"
"""Verdict of a figure of ours no rule or count refers to (a figure that shows the model or
the method, e.g. Figs. 1-3: drawn, with nothing in it to reproduce or not)."""
INPUT = "input, used as given"
"""Verdict of a table the reproduction takes from the paper (Tables 1 and 2)."""
NOT_RECORDED = "not recorded"
"""Verdict of a rule whose evidence this run did not have (e.g. no stored search)."""
NOT_APPLICABLE = "does not apply"
"""Verdict of a rule whose check found nothing to judge in this data."""
ROLE_NONE = "none"

#: rules that stand for others (a verdict only when those cannot be judged, e.g. a condition
#: without designs): without a verdict their row is left out; the rules they stand for carry it
STANDS_FOR = {"conditionsCompared": ("firstMostStable", "firstLeastRobust", "thirdMostRobust", "secondVsThird")}

#: the paper's appendix table of vehicle data (Appendix Table 1) and ours (tables/<name>.tex)
APPENDIX_TABLE = ("Appendix Table 1", ("appendix_vehicle", "assumptions_model"))
INPUT_CHANGED = "input, partly replaced"
"""Verdict of Appendix Table 1 when the model does not use every printed value as printed."""

#: report rules that state the same as a kind of fact of ``data/evidence.toml`` (its
#: comment: "The report's rule 'setsPass' ... is the same statement as the facts passes.s1-s6")
SAME_AS_FACTS = {"setsPass": "passes_table1"}

COLUMNS = ("item", "kind", "where", "claim", "artefact", "ours", "verdict", "role", "evidence")
SCORECARD = "scorecard"
"""Name of the table (``tables/scorecard.tex``) and of the Markdown (``generated/scorecard.md``)."""


def combine(found: Sequence[str]) -> str:
    """One verdict of several: all reproduced → reproduced, all not → not, else partly.

    Parameters
    ----------
    found : sequence of str
        Verdicts (:data:`robusthunt.analysis.verdicts.REPRODUCED`, ``PARTLY``, ``NOT``);
        others (e.g. :data:`NOT_RECORDED`) are ignored.

    Returns
    -------
    str
        The combined verdict, :data:`NOT_RECORDED` when no verdict is left.
    """
    v = [x for x in found if x in (verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT)]
    if not v:
        return NOT_RECORDED
    if all(x == verdicts.REPRODUCED for x in v):
        return verdicts.REPRODUCED
    return verdicts.NOT if all(x == verdicts.NOT for x in v) else verdicts.PARTLY


def _roles(keys: Sequence[str], facts: pd.DataFrame) -> str:
    found = sorted(set(facts.set_index("key").loc[list(keys), "role"])) if len(keys) else []
    return "+".join(found) if found else ROLE_NONE


def _our_files() -> tuple[dict[int, str], dict[int, str]]:
    """The paper's figure and table numbers → our file (from the outputs registry)."""
    figs = {int(m.group(1)): f"figures/{f}.pdf" for f in outputs.FIGURES if (m := re.match(r"fig(\d+)_", f))}
    tabs = {int(m.group(1)): f"tables/{t}.tex" for t in outputs.TABLES if (m := re.fullmatch(r"table(\d+)", t))}
    return figs, tabs


def _cited_figures(where: str) -> list[int]:
    """Figure numbers a 'where' text cites: "Fig. 7(a)", "3.1, Fig. 4", "Figs. 7a, 8a"."""
    return [int(n) for part in re.findall(r"Figs?\.\s*([\d\s,()a-z]+)", where) for n in re.findall(r"\d+", part)]


def stored_search(n_sets: int, seed: int, thresholds: Thresholds | None = None,
                  results_dir: str | Path | None = None, setup: Setup | None = None) -> pd.DataFrame | None:
    """The results of a design search if it is stored (cache or shipped), else None; never computes.

    Parameters
    ----------
    n_sets, seed : int
        The designs drawn (Section 2.3).
    thresholds : Thresholds, optional
        Table 1 ranges (default ``robusthunt/data/paper/thresholds.csv``).
    results_dir : path, optional
        The search cache (default ``data/results``).
    setup : robusthunt.models.Setup, optional
        The model of the search; default the default model read from its files now.

    Returns
    -------
    DataFrame or None
        One row per design (:func:`robusthunt.search.doe.load_results`).
    """
    key = searchsetup.make_setup(n_sets=n_sets, seed=seed, thresholds=thresholds, setup=setup).key()
    path = Path(results_dir if results_dir is not None else paths.RESULTS) / f"doe-{key}.parquet"
    path = path if path.exists() else shipped.lookup(key)
    return None if path is None else doe.load_results(path)[0]


def search_verdicts(results: pd.DataFrame, conditions=None) -> tuple[list, list[dict]]:
    """The Section 3 rule checks and the three counts from a search's results, as notebook 03 makes them.

    Parameters
    ----------
    results : DataFrame
        All designs of a search (column ``passed``, the indices, the parameters).
    conditions : list of SingleIndexCondition, optional
        Section 3.2 conditions (default ``robusthunt/data/paper/single_index_conditions.csv``).

    Returns
    -------
    (list of RuleCheck, list of dict)
        The checks (:func:`robusthunt.paper.rules.rule_checks_search`) and one count row
        per condition (keys name, condition, published, ours, n_sets, scaled, ratio, verdict).
    """
    conditions = conditions if conditions is not None else load_conditions()
    passed = results[results["passed"].astype(bool)].reset_index(drop=True)
    counts = verdicts.count_rows(conditions, rules.condition_groups(passed, conditions), len(results),
                                 discrete.load_paper_counts())
    return rules.rule_checks_search(passed, conditions, load_design_space()), counts


def labels(folder: str | Path | None = None, main_tex: str | Path | None = None) -> dict[str, str]:
    """Our artefacts' LaTeX labels: ``figures/<name>.pdf`` and ``tables/<name>.tex`` → label.

    A figure's label is the ``\\label`` of the figure environment of ``main.tex`` that
    includes it; a table's is the ``\\label`` in its generated file (the generator sets it).

    Parameters
    ----------
    folder : str | Path, optional
        The output folder with ``tables/`` (default ``paper/``).
    main_tex : str | Path, optional
        The manuscript (default ``paper/main.tex``).

    Returns
    -------
    dict of str to str
        Artefact path (as in the scorecard's ``artefact`` column) → label; an artefact
        without a label (its table not written yet) is missing.
    """
    folder = Path(folder) if folder is not None else paths.PAPER
    tex = Path(main_tex if main_tex is not None else paths.PAPER / "main.tex").read_text(encoding="utf-8")
    out = {}
    for env in re.findall(r"\\begin\{figure\}(.*?)\\end\{figure\}", tex, re.S):
        graphic = re.search(r"\\includegraphics(?:\[[^]]*\])?\{([^}]+)\}", env)
        label = re.search(r"\\label\{([^}]+)\}", env)
        if graphic and label:
            out[f"figures/{graphic.group(1)}.pdf"] = label.group(1)
    for name in outputs.TABLES:
        path = folder / "tables" / f"{name}.tex"
        label = re.search(r"\\label\{([^}]+)\}", path.read_text(encoding="utf-8")) if path.exists() else None
        if label:
            out[f"tables/{name}.tex"] = label.group(1)
    return out


def ref_numbers(folder: str | Path | None = None, aux: str | Path | None = None) -> dict[str, str]:
    """What each of our labels prints: the build's numbers (:func:`aux_numbers`) over the numbers
    that are known before any build (the paper's Tables 1-3 and Figs. 1-13 keep the paper's
    numbers: :data:`robusthunt.paper.outputs.PAPER_NUMBERS`).

    Parameters
    ----------
    folder : str | Path, optional
        The output folder whose tables give the labels (:func:`labels`; default ``paper/``).
    aux : str | Path, optional
        The build's ``.aux`` (default ``paper/main.aux``).

    Returns
    -------
    dict of str to str
        Label → number.
    """
    known = labels(folder)
    fixed = {}
    for name, number in outputs.PAPER_NUMBERS.items():
        for artefact in (f"figures/{name}.pdf", f"tables/{name}.tex"):
            if artefact in known:
                fixed[known[artefact]] = number.split()[-1]
    return {**fixed, **aux_numbers(aux)}


def ref_tex(label: str) -> str:
    """A hyperlinked reference to one of our labels, e.g. ``Table~\\ref{tab:sets}``.

    Parameters
    ----------
    label : str
        A label of main.tex (prefix ``tab:``, ``fig:``, ``sec:`` or ``app:``).

    Returns
    -------
    str
        LaTeX (hyperref makes ``\\ref`` a link).
    """
    return REF_WORDS[label.split(":", 1)[0]][1] + rf"\ref{{{label}}}"


def _row(item, kind, where, claim, artefact, ours, verdict, keys=(), facts=None) -> dict:
    return {"item": item, "kind": kind, "where": where, "claim": claim, "artefact": artefact, "ours": ours,
            "verdict": verdict, "role": _roles(keys, facts), "evidence": tuple(keys)}


def printed_as_used(setup: Setup) -> list[str]:
    """The values of Appendix Table 1 that the model does not use as printed.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model.

    Returns
    -------
    list of str
        Plain-text notes (e.g. ``"I_cx (roll inertia 1.46e+05 kg m2, identified)"``); empty
        when every printed value is used as printed.  Checked: the carbody inertias (exchanged,
        or a roll inertia of their own) and the creep coefficients (a factor other than 1).
    """
    v = setup.vehicle
    out = []
    if v.I_c_roll != v.I_cx:
        out.append(f"I_cx (roll inertia {v.I_c_roll:.3g} kg m2)")
    if v.I_c_yaw != v.I_cz:
        out.append(f"I_cy (yaw inertia {v.I_c_yaw:.3g} kg m2)")
    if v.creep_factor != 1:
        out.append(f"f_11, f_22 (times {v.creep_factor:.4g})")
    return out


def build(table3_frame: pd.DataFrame, ours: pd.DataFrame, sets_checks: Sequence | None,
          search_checks: Sequence | None = None, count_rows: Sequence[Mapping] | None = None,
          facts: pd.DataFrame | None = None, setup: Setup | None = None) -> pd.DataFrame:
    """The scorecard (one row per item of the paper; columns :data:`COLUMNS`).

    Parameters
    ----------
    table3_frame : DataFrame
        :func:`robusthunt.analysis.table3.compare` of our Table 3 with the published one.
    ours : DataFrame
        Our four indices of s1-s6 (index: set), for the sets' own conditions.
    sets_checks, search_checks : sequence of RuleCheck or None
        The rule checks of Sections 4-5 (:func:`~robusthunt.paper.rules.rule_checks_sets`)
        and of Section 3 (:func:`search_verdicts`); None: not available to this run
        (the rows say :data:`NOT_RECORDED`).
    count_rows : sequence of dict, optional
        The three counts (:func:`search_verdicts`; keys condition, published, ours, n_sets,
        ratio, verdict).
    facts : DataFrame, optional
        The evidence catalogue (default :func:`robusthunt.identification.evidence.load_evidence`).
    setup : robusthunt.models.Setup, optional
        The model (default: the default model read from its files now); Appendix Table 1's
        verdict says whether it uses every printed value as printed (:func:`printed_as_used`).

    Returns
    -------
    DataFrame
        Columns item, kind (table / figure / count / rule / statement), where (in the
        paper), claim (the paper's, LaTeX text), artefact (our file, relative to the output
        folder), ours (our value in words), verdict, role (fit / holdout / none) and
        evidence (the keys of its facts in ``data/evidence.toml``).
    """
    facts = facts if facts is not None else evidence.load_evidence()
    by_kind = {k: list(g["key"]) for k, g in facts.groupby("kind", sort=False)}
    figs, tabs = _our_files()
    rows: list[dict] = []
    # --- the paper's tables
    t3_keys = by_kind.get("table3", [])
    n_rep = int((table3_frame["verdict"] == verdicts.REPRODUCED).sum())
    for n in range(1, max(tabs) + 1):
        art = tabs.get(n, "")
        if n == 3:
            rows.append(_row("Table 3", "table", "Section 4, Table 3", "the four indices of the typical sets s1--s6",
                             f"{art}, tables/repro_table3.tex",
                             f"{n_rep} of {len(table3_frame)} values within tolerance",
                             combine(table3_frame["verdict"]), t3_keys, facts))
        else:
            rows.append(_row(f"Table {n}", "table", f"Table {n}", "", art, "", INPUT if art else NOT_DRAWN, (), facts))
    changed = printed_as_used(setup if setup is not None else load_setup())
    rows.append(_row(APPENDIX_TABLE[0], "table", APPENDIX_TABLE[0], "the vehicle data",
                     ", ".join(f"tables/{t}.tex" for t in APPENDIX_TABLE[1]),
                     ("not used as printed: " + ", ".join(changed)) if changed else "every value used as printed",
                     INPUT_CHANGED if changed else INPUT, (), facts))
    # --- the typical sets' own conditions (Sections 3.3-3.5)
    conds = {c.number: c for c in load_conditions()}
    cfacts = facts[facts["kind"] == "condition"]
    met = [verdicts.REPRODUCED
           if conds[int(f["condition"])].passes([ours.loc[f["set"], conds[int(f["condition"])].index]])[0]
           else verdicts.NOT for _, f in cfacts.iterrows()]
    rows.append(_row("Sets' conditions", "statement", "Sections 3.3--3.5",
                     "each typical set meets the condition it was "
                     "picked for", "tables/table3.tex", f"{met.count(verdicts.REPRODUCED)} of {len(met)} sets",
                     combine(met), list(cfacts["key"]), facts))
    # --- the counts
    counts = {int(r["condition"]): r for r in (count_rows or [])}
    published = discrete.load_paper_counts().set_index("condition")["paper_count"]
    n_paper = verdicts.criteria()["counts"]["published_n_sets"]
    for _, f in facts[facts["kind"] == "count"].iterrows():
        r = counts.get(int(f["condition"]))
        fig = figs.get((_cited_figures(f["where"]) or [0])[0], "")
        rows.append(_row(f"Count, condition {int(f['condition'])}", "count", f["where"],
                         f"{int(published[int(f['condition'])]):,} of {n_paper:,} designs",
                         ", ".join(x for x in ("tables/repro_counts.tex", fig) if x),
                         f"{int(r['ours']):,} of {int(r['n_sets']):,} (ratio {r['ratio']:.2f})" if r else "",
                         r["verdict"] if r else NOT_RECORDED, [f["key"]], facts))
    # --- the rules and statements
    checks = {c.key: c for group in (search_checks, sets_checks) if group for c in group}
    given = {"search": search_checks is not None, "sets": sets_checks is not None}
    for key, rule in rules.REGISTRY.items():
        c = checks.get(key)
        if c is None and key in STANDS_FOR:
            continue
        verdict = c.verdict if c else NOT_APPLICABLE if given.get(rule.group) else NOT_RECORDED
        claim = c.statement if c else rule.statement if isinstance(rule.statement, str) else rule.criterion
        if key in SAME_AS_FACTS:
            keys = by_kind.get(SAME_AS_FACTS[key], [])
        else:
            keys = list(facts.loc[facts["rule"] == key, "key"]) if "rule" in facts else []
        table = f"tables/repro_rules_{rule.group}.tex"
        art = ", ".join([table, *(figs[n] for n in _cited_figures(rule.where) if n in figs)])
        kind = "rule" if rule.group == "search" else "statement"
        where = rule.where if rule.where.startswith("Section") else f"Section {rule.where}"
        rows.append(_row(key, kind, where, claim, art, c.evidence if c else "", verdict, keys, facts))
    # --- the paper's figures: verdict and role of what cites them
    for n in range(1, max(figs) + 1):
        citing = [r for r in rows if r["kind"] != "table" and n in _cited_figures(r["where"])]
        keys = [k for r in citing for k in r["evidence"]]
        verdict = combine([r["verdict"] for r in citing]) if citing else NO_VERDICT
        rows.append(_row(f"Fig. {n}", "figure", f"Fig. {n}", "", figs.get(n, ""),
                         f"{len(citing)} rules and counts cite it" if citing else "",
                         verdict if n in figs else NOT_DRAWN, keys, facts))
    order = {"table": 0, "figure": 1, "count": 2, "statement": 4, "rule": 3}
    df = pd.DataFrame(rows, columns=list(COLUMNS))
    return df.sort_values("kind", key=lambda s: s.map(order), kind="stable").reset_index(drop=True)


def _verdict_cell(v: str) -> str:
    return verdicts.verdict_tex(v) if v in (verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT) else tex_escape(v)


def _ours(r, known: Mapping[str, str], ref) -> str:
    """The "ours" cell: each artefact as a reference (``ref(label)``), else its file name."""
    refs = [known[a] for a in r["artefact"].split(", ") if a in known]
    missing = [a for a in r["artefact"].split(", ") if a and a not in known]
    return ", ".join([ref(x) for x in refs] + missing)


def latex_tex(card: pd.DataFrame, folder: str | Path | None = None) -> str:
    """The scorecard as a LaTeX longtable (``\\input{tables/scorecard.tex}``).

    Parameters
    ----------
    card : DataFrame
        :func:`build`.
    folder : str | Path, optional
        The output folder whose tables give the labels (:func:`labels`; default ``paper/``).

    Returns
    -------
    str
        Columns: the paper's item (where, and the claim for rules and statements), ours (a
        hyperlinked reference to our table or figure: :func:`ref_tex`), verdict, evidence role.
    """
    known = labels(folder)
    body, mids = [], []
    for i, r in card.iterrows():
        item = tex_escape(r["item"]) if r["kind"] in ("table", "figure", "count") else rf"{r['where']}: {r['claim']}"
        if r["kind"] in ("table", "count") and r["claim"]:
            item += rf" ({r['claim']})"
        ours = _ours(r, known, ref_tex).replace("_", r"\_") or "---"
        body.append([item, ours, _verdict_cell(r["verdict"]), r["role"]])
        if i + 1 < len(card) and card["kind"].iloc[i + 1] != r["kind"]:
            mids.append(i)
    items = card[card["kind"] != "figure"]
    n = verdicts.verdict_counts(items["verdict"])
    caption = (r"Scorecard: every table, figure, count, rule and statement of the paper, where ours is (linked), "
               r"its verdict and the role of its evidence (fit: the identification may have "
               r"used it; holdout: it only judges the result). A figure's verdict combines those of the rules and "
               rf"counts that cite it. Of the {len(items)} tables, counts, rules and statements, "
               rf"{n[verdicts.REPRODUCED]} are reproduced, {n[verdicts.PARTLY]} partly, {n[verdicts.NOT]} not.")
    return latex_table(["The paper", "Ours", "Verdict", "Role"], body,
                       r"p{0.5\linewidth} >{\raggedright\arraybackslash}p{0.17\linewidth} "
                       r">{\raggedright\arraybackslash}p{0.12\linewidth} l", caption=caption, label="tab:scorecard",
                       long=True, size=r"\footnotesize", midrules_after=mids)


def markdown(card: pd.DataFrame, folder: str | Path | None = None, numbers: Mapping[str, str] | None = None,
             tokens: bool = False) -> str:
    """The scorecard as a Markdown table (for the README): item, where, ours, verdict, role.

    Parameters
    ----------
    card : pd.DataFrame
        The scorecard (one row per item).
    folder : str | Path, optional
        The output folder whose tables give the labels (:func:`labels`; default ``paper/``).
    numbers : Mapping[str, str], optional
        Label → number: "ours" reads "Table 3", "Fig. 10" (default :func:`ref_numbers`, the
        last build's numbers where there is one).
    tokens : bool, default False
        Leave each reference as a token ``[[ref:<label>]]`` that
        :func:`robusthunt.artefacts.readme.resolve` replaces
        once the manuscript is built (``python -m robusthunt.cli.readme`` does; :func:`write`
        writes the Markdown so).

    Returns
    -------
    str
        The Markdown table.
    """
    def text(s: str) -> str:
        for a, b in ((r"\,\%", " %"), (r"\%", "%"), (r"\,", " "), ("--", "–"), ("|", r"\|")):
            s = s.replace(a, b)
        return s
    known = labels(folder)
    if tokens:
        def ref(x: str) -> str:
            return f"[[ref:{x}]]"
    else:
        numbers = ref_numbers(folder) if numbers is None else numbers

        def ref(x: str) -> str:
            return ref_text(x, numbers)
    lines = ["| the paper | ours | verdict | role |", "|---|---|---|---|"]
    for _, r in card.iterrows():
        item = r["item"] if r["kind"] in ("table", "figure", "count") else f"{r['where']}: {text(r['claim'])}"
        lines.append(f"| {item} | {_ours(r, known, ref) or '—'} | **{r['verdict']}** | {r['role']} |")
    return "\n".join(lines) + "\n"


def write(folder: str | Path, card: pd.DataFrame) -> list[Path]:
    """Write ``<folder>/tables/scorecard.tex`` and ``<folder>/generated/scorecard.md``; returns the paths.

    The Markdown keeps its references as tokens (:func:`markdown` with ``numbers=None``):
    their numbers are known once LaTeX has run (:func:`robusthunt.artefacts.readme.resolve`).

    Parameters
    ----------
    folder : str | Path
        The output folder.
    card : pd.DataFrame
        The scorecard.

    Returns
    -------
    list[Path]
        The two paths.
    """
    folder = Path(folder)
    out = []
    for sub, name, text in (("tables", f"{SCORECARD}.tex", latex_tex(card, folder)),
                            ("generated", f"{SCORECARD}.md", markdown(card, folder, tokens=True))):
        (folder / sub).mkdir(parents=True, exist_ok=True)
        (folder / sub / name).write_text(text, encoding="utf-8")
        out.append(folder / sub / name)
    return out
