"""Another model's paper-size search beside the default's (Appendix ``app:models``).

The manuscript sets the three models (:mod:`robusthunt.models`) side by side on the fit
evidence (Table 3, cross-validation: notebook 00) and on the hold-out evidence of the search:
designs passing Table 1, the three single-index condition counts (Section 3.2) and the
matching rules of Section 3.  For a model whose paper-size search is shipped
(``data/shipped/``), these are computed here from its results, with the same conditions,
Table 1 and rule registry as the default model's (notebook 03); nothing is recorded by hand.
A model without a shipped search has no summary (``None``): the handbook model's recorded
search (``data/handbook_search_record.toml``) stands in for it.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

from ..analysis import models, verdicts
from ..analysis.designspace import PAPER_N_SETS, PAPER_SEED, DesignSpace
from ..analysis.models import Setup
from ..analysis.thresholds import SingleIndexCondition, Thresholds
from ..artefacts import shipped
from ..search import searchsetup
from . import cache, latex
from .rules import condition_groups, rule_checks_search

#: the macro word of each single-index condition (Section 3.2)
CONDITION_WORDS = {1: "First", 2: "Second", 3: "Third"}


def search_summary(setup: Setup, thresholds: Thresholds, conditions: Sequence[SingleIndexCondition],
                   space: DesignSpace) -> dict | None:
    """Counts and matching-rule verdicts of a model's shipped paper-size search.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The model whose search is summarised.
    thresholds : Thresholds
        Table 1 ranges (the search's key includes them).
    conditions : sequence of SingleIndexCondition
        The three single-index conditions of Section 3.2.
    space : DesignSpace
        Table 2, whose intervals the matching rules read.

    Returns
    -------
    dict or None
        ``None`` when no paper-size search of this model and Table 1 is shipped (nothing is
        computed then: a search takes an hour or more). Otherwise ``model``, ``key``,
        ``n_sets``, ``passed`` (designs passing Table 1), ``counts`` (condition number →
        designs), ``rules_total`` and ``rules`` (verdict → number of matching rules).
    """
    key = searchsetup.make_setup(n_sets=PAPER_N_SETS, seed=PAPER_SEED, thresholds=thresholds, setup=setup).key()
    if shipped.lookup(key) is None:
        return None
    search = cache.cached_search(PAPER_N_SETS, PAPER_SEED, thresholds, progress=False, setup=setup)
    passed = search.passed
    counts = {k: len(g) for k, g in condition_groups(passed, conditions).items()}
    checks = rule_checks_search(passed, conditions, space)
    return {"model": setup.name, "key": key, "n_sets": len(search.results), "passed": len(passed),
            "counts": counts, "rules_total": len(checks),
            "rules": dict(verdicts.verdict_counts(r.verdict for r in checks))}


#: the model whose shipped search the manuscript's three-model table sets beside the default's
#: (the first identification; the handbook model's search is recorded, not shipped)
COMPARED = "identified"
#: macro prefix of :data:`COMPARED`
COMPARED_PREFIX = "id"
_FIELDS = ("NSets", "Passed", "CountFirst", "CountSecond", "CountThird", "RulesSearchReproduced",
           "RulesSearchTotal")


def compared_macros(thresholds: Thresholds, conditions: Sequence[SingleIndexCondition],
                    space: DesignSpace) -> dict[str, str]:
    """The macros of :data:`COMPARED`'s shipped paper-size search (notebook 03).

    Parameters
    ----------
    thresholds : Thresholds
        Table 1 ranges of the notebook's run.
    conditions : sequence of SingleIndexCondition
        The notebook's single-index conditions.
    space : DesignSpace
        Table 2.

    Returns
    -------
    dict of str to str
        :func:`summary_macros` with prefix :data:`COMPARED_PREFIX`; every value ``n/a`` when
        no search of that model with these thresholds is shipped (e.g. a run with other
        thresholds).
    """
    summary = search_summary(models.load(COMPARED), thresholds, conditions, space)
    if summary is None:
        return {latex.macro_key(COMPARED_PREFIX, f): "n/a" for f in _FIELDS}
    return summary_macros(COMPARED_PREFIX, summary)


def summary_macros(prefix: str, summary: Mapping) -> dict[str, str]:
    """The numbers of :func:`search_summary` as LaTeX macro text.

    Parameters
    ----------
    prefix : str
        Macro prefix, e.g. ``id`` for the identified model.
    summary : Mapping
        :func:`search_summary`'s result.

    Returns
    -------
    dict of str to str
        ``<prefix>NSets``, ``<prefix>Passed``, ``<prefix>CountFirst/Second/Third``,
        ``<prefix>RulesSearchReproduced``, ``<prefix>RulesSearchTotal``.
    """
    return {
        latex.macro_key(prefix, "NSets"): latex.fmt(summary["n_sets"]),
        latex.macro_key(prefix, "Passed"): latex.fmt(summary["passed"]),
        **{latex.macro_key(prefix, "Count", CONDITION_WORDS[k]): latex.fmt(v) for k, v in summary["counts"].items()},
        latex.macro_key(prefix, "RulesSearchReproduced"): latex.fmt(summary["rules"].get(verdicts.REPRODUCED, 0)),
        latex.macro_key(prefix, "RulesSearchTotal"): latex.fmt(summary["rules_total"]),
    }
