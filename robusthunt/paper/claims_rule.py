"""The claim on the hunting-mode rule's origin (:data:`robusthunt.paper.claims.REGISTRY`, ``claimShareOrigin``):
derived before the fit from the current model, or not, and whether its wheelset threshold is the
first identification's fitted value.
"""
from __future__ import annotations

from . import latex


def _share_fitted(inputs) -> bool:
    fitted = inputs.earlier["chosen"].get("min_wheelset_share")
    return fitted is not None and abs(float(fitted) - float(inputs.rule_share)) <= 1e-12


def share_origin(inputs) -> str:
    """Where the rule's values come from: derived before the fit (the generated derivation holds), or not;
    and whether its wheelset threshold is the first identification's fitted value.

    Parameters
    ----------
    inputs : robusthunt.paper.claims.ClaimInputs
        The claims' inputs (``rule_derived``, ``rule_share``, ``earlier``).

    Returns
    -------
    str
        The clause (claim ``claimShareOrigin``).
    """
    fitted = inputs.earlier["chosen"].get("min_wheelset_share")
    other = "" if fitted is None else f" ({latex.fmt(float(fitted), 2)})"
    if inputs.rule_derived:
        head = ("are derived before the fit, none chosen: the band's top from Klingel's kinematic frequency, the "
                "two thresholds as the gaps of the modes' own distributions in the model before its fit")
        tail = ("; its wheelset threshold equals the first identification's fitted value" if _share_fitted(inputs)
                else f"; its wheelset threshold ({inputs.rule_share:.3g}) is not the first identification's "
                     f"fitted value{other}")
        return head + tail
    if _share_fitted(inputs):
        return "are not derived: its wheelset threshold is a reading equal to the first identification's fitted value"
    return (f"are not derived from the current model before its fit (its wheelset threshold {inputs.rule_share:.3g} "
            f"is not the first identification's fitted value{other})")


def share_origin_short(inputs) -> str:
    """:func:`share_origin` for the Conclusions.

    Parameters
    ----------
    inputs : robusthunt.paper.claims.ClaimInputs
        The claims' inputs.

    Returns
    -------
    str
        The clause.
    """
    if inputs.rule_derived:
        return "are derived before the fit"
    return "include a reading, not derived" if _share_fitted(inputs) else "are not derived from the current model"
