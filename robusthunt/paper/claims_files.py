"""The claims' inputs, read from the generated results, and their fragment written
(:mod:`robusthunt.paper.claims`).

:func:`load_inputs` reads what the claims rest on as it is when the paper is rendered; :func:`write`
stores the claims as the fragment ``numbers-claims.json`` and rebuilds ``numbers.tex`` (notebook 04
calls it after its own fragment)::

    python -m robusthunt.cli.claims --write paper/generated   # rewrite it from the files there
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

from .. import paths
from ..analysis import verdicts
from ..analysis.thresholds import load_conditions, load_thresholds
from ..errors import RobusthuntError
from ..identification import evidence, identify
from ..model.setup import DEFAULT, load
from . import latex
from .claims import SECTION, ClaimInputs, macros
from .families_tables import condition
from .identification import misses


def _int(text: str) -> int:
    """A count as :func:`robusthunt.paper.latex.fmt` wrote it (``1\\,234``) → 1234."""
    return int(text.replace(r"\,", "").strip())


def fragment_inputs(fragments: Mapping[str, Mapping[str, str]]) -> tuple[dict, list[dict]]:
    """The verdict counts of the rules and the count verdicts, from notebooks 03's and 04's fragments.

    Parameters
    ----------
    fragments : Mapping
        :func:`robusthunt.paper.latex.read_fragments` of the generated folder.

    Returns
    -------
    (dict, list of dict)
        ``rule_counts`` and ``counts`` of :class:`ClaimInputs`.
    """
    vals = {k: v for frag in fragments.values() for k, v in frag.items()}
    need = [f"nRules{m}{w}" for m in ("Search", "Sets") for w in ("Reproduced", "Partly", "Not")] + [
        f"count{p}{w}" for p in ("Ratio", "Verdict") for w in ("First", "Second", "Third")]
    if missing := [k for k in need if k not in vals]:
        raise RobusthuntError(f"claims: the fragments lack {', '.join(missing)} (run notebooks 03 and 04 first)")
    words = {verdicts.REPRODUCED: "Reproduced", verdicts.PARTLY: "Partly", verdicts.NOT: "Not"}
    rule_counts = {g: {v: _int(vals[f"nRules{m}{w}"]) for v, w in words.items()}
                   for g, m in (("search", "Search"), ("sets", "Sets"))}
    counts = [{"word": w, "ratio": vals[f"countRatio{w}"], "verdict": vals[f"countVerdict{w}"]}
              for w in ("First", "Second", "Third")]
    return rule_counts, counts


def load_inputs(generated: str | Path, model: str = DEFAULT) -> ClaimInputs:
    """:class:`ClaimInputs` from the generated results, as they are now.

    Parameters
    ----------
    generated : str | Path
        The ``generated`` folder of the output (its ``numbers-03.json`` and ``numbers-04.json``).
    model : str, default :data:`robusthunt.model.setup.DEFAULT`
        The model whose identification and families report are read (one with an identification).

    Returns
    -------
    ClaimInputs
        The inputs.
    """
    setup = load(model)
    ident = json.loads(identify.IDENTIFICATIONS[model][1].read_text(encoding="utf-8"))
    facts = evidence.load_evidence()
    rule_counts, counts = fragment_inputs(latex.read_fragments(generated))
    th = load_thresholds()
    families = json.loads((paths.generated(model) / "families_report.json").read_text(encoding="utf-8"))
    picks = {n: condition(families, th[n].speed_kmh, th[n].conicity)["default"] for n in ("zeta_low", "zeta_norm")}
    miss = misses(ident, facts, th, load_conditions(), setup.settings.n_par)
    return ClaimInputs(
        ident=ident, fit_tol=identify.fit_targets(facts).tol, report_tol=verdicts.table3_tolerance(),
        misses=[float(x) for x in miss["beyond"]],
        prediction_criteria={**evidence.prediction_criteria(), "cv_ratio_max": evidence.acceptance()["cv_ratio_max"]},
        earlier=json.loads(paths.IDENTIFICATION.read_text(encoding="utf-8")),
        earlier_population=json.loads((paths.generated("identified") / "population_report.json").read_text("utf-8")),
        families=families, low_picks=picks["zeta_low"], norm_picks=picks["zeta_norm"],
        rule_share=float(setup.rule.min_wheelset_share), rule_counts=rule_counts, counts=counts,
        rule_derived=rule_is_derived(setup) if model == paths.DEFAULT_MODEL else False)


def rule_is_derived(setup) -> bool:
    """Whether the model's rule is the generated derivation (rounded) and that derivation is current.

    Parameters
    ----------
    setup : robusthunt.models.Setup
        The default model.

    Returns
    -------
    bool
        ``True`` when ``data/generated/<model>/rule_derivation.json`` exists, its key is the key of the
        derivation's inputs now (:func:`robusthunt.forensics.rule_derivation.derivation_key`) and
        its rounded rule is the model's rule.
    """
    import math

    from ..forensics import rule_derivation as rd
    from ..model.modes import HuntingRule
    try:
        derived = rd.load_derived()
    except rd.RuleDerivationError:
        return False
    spec = rd.load_spec()
    prior, designs, conds = rd.inputs(spec)
    values = {k: (math.inf if v is None else v) for k, v in derived["rule_file"].items()}
    return derived["key"] == rd.derivation_key(prior, designs, conds, spec) and HuntingRule(**values) == setup.rule


def write(generated: str | Path, model: str = DEFAULT) -> Path:
    """Write the claims fragment ``numbers-claims.json`` and rebuild ``numbers.tex``.

    Parameters
    ----------
    generated : str | Path
        The ``generated`` folder (with the fragments of notebooks 03 and 04).
    model : str, default :data:`robusthunt.model.setup.DEFAULT`
        As :func:`load_inputs`.

    Returns
    -------
    Path
        The path of ``numbers.tex``.
    """
    return latex.update_numbers(generated, SECTION, macros(load_inputs(generated, model)))
