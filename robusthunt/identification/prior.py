"""The model before its fit: every identification candidate at its prior.

The hunting-mode rule of the default model is derived from this model's modes
(:mod:`robusthunt.forensics.rule_derivation`), so that no fitted value enters it.
"""
from __future__ import annotations

from typing import Any

from ..analysis.models import Setup
from ..model.setup import from_files
from .evidence import Candidates
from .fit import apply_choice


def prior_choice(candidates: Candidates) -> dict[str, Any]:
    """Every candidate at its prior (the handbook or typical reading), field → SI value.

    Parameters
    ----------
    candidates : Candidates
        The candidates.

    Returns
    -------
    dict[str, Any]
        The continuous and discrete candidates' priors.
    """
    return {**{x.field: x.prior for x in candidates.continuous}, **{d.field: d.prior for d in candidates.discrete}}


def prior_model(candidates: Candidates) -> Setup:
    """The model before its fit: the candidates' base model with every candidate at its prior.

    Parameters
    ----------
    candidates : Candidates
        The candidates (their base files and priors).

    Returns
    -------
    Setup
        The base model with :func:`prior_choice` applied (named ``"identified"`` by :func:`apply_choice`).
    """
    return apply_choice(from_files("base", *candidates.base_files()), prior_choice(candidates), candidates)
