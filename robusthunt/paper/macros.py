"""The numbers the manuscript quotes from notebooks 02, 03 and 04, as LaTeX macros.

Each function returns ``{macro name: LaTeX text}`` for one notebook, which stores it with
:func:`robusthunt.paper.latex.update_numbers` (fragment ``numbers-02.json`` ... and
``numbers.tex``).  The notebooks compute; these functions only format (the number
formatting itself is :func:`robusthunt.paper.latex.fmt`).  Notebook 00's macros are
:func:`robusthunt.paper.identification.macros`, notebook 05's
:func:`robusthunt.paper.beyond_report.macros`.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import pandas as pd

from .. import paths
from ..analysis import verdicts
from ..analysis.indices import IndexSettings
from ..analysis.thresholds import SingleIndexCondition, Thresholds
from ..names import INDEX_NAMES, PARAMETER_NAMES
from .cache import SearchResult
from .latex import condition_macros, fmt, index_settings_macros, macro_key, path_tex, tex_escape, threshold_macros


def condition_word(condition: SingleIndexCondition) -> str:
    """The first word of a Section 3.2 condition's name, for labels and macro names.

    Parameters
    ----------
    condition : SingleIndexCondition
        A condition of ``robusthunt/data/paper/single_index_conditions.csv`` ("First Condition", ...).

    Returns
    -------
    str
        ``"First"``, ``"Second"``, ``"Third"``.
    """
    return condition.name.split()[0]


def run_note(n_sets: int, paper_n_sets: int) -> str:
    """The manuscript's note on a reduced design search (empty for a paper-size one).

    Parameters
    ----------
    n_sets : int
        The designs drawn in this build's search.
    paper_n_sets : int
        The designs of the paper's search (Section 2.3: 50,000).

    Returns
    -------
    str
        A bold LaTeX sentence when ``n_sets < paper_n_sets``, else ``""``.
    """
    if n_sets >= paper_n_sets:
        return ""
    return (rf"\textbf{{Quick build:}} this document was built from a reduced design search of {fmt(n_sets)} "
            rf"designs instead of the paper's {fmt(paper_n_sets)}; counts are compared per design drawn.")


def search_macros(search: SearchResult, stages: pd.DataFrame, thresholds: Thresholds, settings: IndexSettings,
                  paper_n_sets: int) -> dict[str, str]:
    """Notebook 02's macros: the design search of Fig. 2 and the thresholds of Table 1.

    Parameters
    ----------
    search : robusthunt.paper.cache.SearchResult
        The search: every design drawn (column ``passed``), its configuration (``seed``,
        ``method``), its file, where it came from and its wall time [s] (NaN: not recorded).
    stages : DataFrame
        :func:`robusthunt.search.discrete.stage_counts` (columns stage, reached, passed).
    thresholds : Thresholds
        Table 1 as used by the search.
    settings : IndexSettings
        How the robustness indices were sampled.
    paper_n_sets : int
        The paper's number of designs (Section 2.3).

    Returns
    -------
    dict
        Macro name -> LaTeX text.
    """
    results = search.results
    n = len(results)
    n_passed = int(results["passed"].sum())
    return {
        "nSets": fmt(n),
        "searchSeed": fmt(int(search.config["seed"]), thousands=False),
        "samplingMethod": tex_escape(search.config["method"]),
        "nPassed": fmt(n_passed),
        "passPercent": fmt(100 * results["passed"].mean(), 1),
        "paperNSets": fmt(paper_n_sets),
        "quickRun": "yes" if n < paper_n_sets else "no",
        "searchMinutes": fmt(search.elapsed_s / 60, 1),
        "searchSource": tex_escape(search.source),
        "searchKey": tex_escape(search.path.stem),
        "runNote": run_note(n, paper_n_sets),
        **{macro_key("reached", s): fmt(int(r)) for s, r in zip(stages["stage"], stages["reached"])},
        **{macro_key("passedAt", s): fmt(int(p)) for s, p in zip(stages["stage"], stages["passed"])},
        **threshold_macros(thresholds),
        **index_settings_macros(settings),
    }


def matching_macros(passed: pd.DataFrame, polylines: pd.DataFrame, conditions: Sequence[SingleIndexCondition],
                    count_rows: Sequence[Mapping[str, Any]], rules: Sequence, handbook: Mapping[str, Any]
                    ) -> dict[str, str]:
    """Notebook 03's macros: the passing designs, the condition counts and the Section 3 rules.

    Parameters
    ----------
    passed : DataFrame
        The designs that passed Table 1.
    polylines : DataFrame
        Their distinct discrete polylines, most frequent first (:func:`robusthunt.search.discrete.polylines`).
    conditions : sequence of SingleIndexCondition
        The three conditions of Section 3.2.
    count_rows : sequence of dict
        :func:`robusthunt.analysis.verdicts.count_rows`, in the order of ``conditions``.
    rules : sequence of RuleCheck
        The Section 3 rule checks (:func:`robusthunt.paper.rules.rule_checks_search`).
    handbook : mapping
        The handbook model's recorded search (:func:`robusthunt.models.handbook_record`).

    Returns
    -------
    dict
        Macro name -> LaTeX text.
    """
    word = [condition_word(c) for c in conditions]
    vc = verdicts.verdict_counts(r.verdict for r in rules)
    top = polylines[list(PARAMETER_NAMES)].iloc[0] if len(polylines) else None
    return {
        "nPassedThree": fmt(len(passed)),
        "nPolylines": fmt(len(polylines)),
        "topPolylineCount": fmt(int(polylines["count"].iloc[0])) if len(polylines) else "0",
        "topPolyline": "(" + ", ".join(str(int(x)) for x in top) + ")" if top is not None else "n/a",
        **condition_macros(conditions),
        **{macro_key("count", w): fmt(int(r["ours"])) for w, r in zip(word, count_rows)},
        **{macro_key("paperCount", w): fmt(int(r["published"])) for w, r in zip(word, count_rows)},
        **{macro_key("scaledCount", w): fmt(r["scaled"], 0) for w, r in zip(word, count_rows)},
        **{macro_key("countRatio", w): fmt(r["ratio"], 1) for w, r in zip(word, count_rows)},
        **{macro_key("countVerdict", w): r["verdict"] for w, r in zip(word, count_rows)},
        # the handbook model's recorded paper-size search, beside ours (data/handbook_search_record.toml)
        **{macro_key("hbCount", k.capitalize()): fmt(v) for k, v in handbook["counts"].items()},
        "hbPassed": fmt(handbook["stages"]["std_par"]),
        "hbNSets": fmt(handbook["run"]["n_sets"]),
        "hbRulesSearchReproduced": fmt(handbook["rules_search"]["reproduced"]),
        "hbRulesSearchTotal": fmt(handbook["rules_search"]["total"]),
        "hbCommit": handbook["run"]["commit"],
        "hbRecordFile": path_tex(paths.DATA / "handbook_search_record.toml"),
        "nRulesSearch": fmt(len(rules)),
        "nRulesSearchReproduced": fmt(vc[verdicts.REPRODUCED]),
        "nRulesSearchPartly": fmt(vc[verdicts.PARTLY]),
        "nRulesSearchNot": fmt(vc[verdicts.NOT]),
    }


def _rule_counts(prefix: str, rules: Sequence) -> dict[str, str]:
    vc = verdicts.verdict_counts(r.verdict for r in rules)
    return {f"{prefix}Reproduced": fmt(vc[verdicts.REPRODUCED]), f"{prefix}Partly": fmt(vc[verdicts.PARTLY]),
            f"{prefix}Not": fmt(vc[verdicts.NOT])}


def stability_macros(*, ours: pd.DataFrame, mae: Mapping[str, float], frame: pd.DataFrame,
                     critical: pd.DataFrame, critical_conicity: float, rules: Sequence, n_passing: int,
                     model: str, other: str, alt_mae: Mapping[str, float], alt_rules: Sequence,
                     alt_n_passing: int, params: Mapping[str, Any], map_speeds_kmh: Sequence[float],
                     map_conicities: Sequence[float],
                     model_rules: Mapping[str, Sequence] | None = None) -> dict[str, str]:
    """Notebook 04's macros: Table 3, the critical speeds, the Section 4 statements, every model.

    Parameters
    ----------
    ours : DataFrame
        Our indices [-] of s1-s6 (rows: sets, columns: :data:`robusthunt.names.INDEX_NAMES`).
    mae : mapping
        Mean absolute difference, ours against the paper, of Table 3 per index [-]
        (:func:`robusthunt.analysis.table3.mae`).
    frame : DataFrame
        :func:`robusthunt.analysis.table3.compare` (one row per value, column ``verdict``).
    critical : DataFrame
        Critical speeds [km/h], rows: sets, columns (conicity, mode)
        (:func:`robusthunt.paper.typical_sets.critical_speeds`).
    critical_conicity : float
        The conicity [-] of the critical speeds quoted in the text (Table 1's normal one).
    rules : sequence of RuleCheck
        The Section 4 statements checked with the model in use.
    n_passing : int
        How many of s1-s6 pass all of Table 1 with the model in use.
    model, other : str
        The model in use and the other named model.
    alt_mae : mapping
        The same as ``mae`` with the other model.
    alt_rules : sequence of RuleCheck
        The same as ``rules`` with the other model.
    alt_n_passing : int
        The same as ``n_passing`` with the other model.
    params : mapping
        Notebook 04's checked parameters (``f_max_hz``, the ``locus_*`` grid).
    map_speeds_kmh, map_conicities : sequence of float
        The axes of Fig. 13 [km/h], [-].
    model_rules : mapping, optional
        Model name -> its Section 4 statements checked on the same grids, for every named model
        (``rulesSets<Name>Reproduced`` / ``Partly`` / ``Not``, the three-model table).

    Returns
    -------
    dict
        Macro name -> LaTeX text.
    """
    sets = [str(s) for s in ours.index]
    vc_values = verdicts.verdict_counts(frame["verdict"])
    tol = verdicts.table3_tolerance()
    return {
        "nTypicalSets": fmt(len(sets)),
        **{macro_key("ours", i, s): fmt(ours.loc[s, i], 3) for s in sets for i in INDEX_NAMES},
        **{macro_key("mae", i): fmt(mae[i], 3) for i in INDEX_NAMES},
        **{macro_key("tol", i): fmt(tol[i], 2) for i in INDEX_NAMES},
        **{macro_key("crit", "hunting", s): fmt(critical.loc[s, (critical_conicity, "hunting")], 0) for s in sets},
        "critConicity": fmt(critical_conicity, 2),
        "fMaxHz": fmt(params["f_max_hz"], 0),
        "nValues": fmt(len(frame)),
        "nValuesReproduced": fmt(vc_values[verdicts.REPRODUCED]),
        "nValuesPartly": fmt(vc_values[verdicts.PARTLY]),
        "nValuesNot": fmt(vc_values[verdicts.NOT]),
        "nRulesSets": fmt(len(rules)),
        **_rule_counts("nRulesSets", rules),
        "nSetsPassing": fmt(int(n_passing)),
        "modelName": model,
        "otherModel": other,
        **{macro_key("altMae", i): fmt(alt_mae[i], 3) for i in INDEX_NAMES},
        "altNSetsPassing": fmt(int(alt_n_passing)),
        **_rule_counts("altRulesSets", alt_rules),
        **{k: v for name, checks in (model_rules or {}).items()
           for k, v in _rule_counts(macro_key("rulesSets", name), checks).items()},
        "locusConicity": fmt(params["locus_conicity"], 2),
        "locusSpeed": fmt(params["locus_speed_kmh"], 0),
        "locusNSpeeds": fmt(params["locus_n_speeds"]),
        "locusNConicities": fmt(params["locus_n_conicities"]),
        "locusSpeedRange": f"{params['locus_speed_min_kmh']:g}--{params['locus_speed_max_kmh']:g}",
        "locusConicityRange": f"{params['locus_conicity_min']:g}--{params['locus_conicity_max']:g}",
        "mapSpeedRange": f"{map_speeds_kmh[0]:g}--{map_speeds_kmh[-1]:g}",
        "mapConicityRange": f"{map_conicities[0]:g}--{map_conicities[-1]:g}",
        "mapGrid": rf"{len(map_speeds_kmh)}\,$\times$\,{len(map_conicities)}",
    }
