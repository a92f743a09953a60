"""The statements on Table 3, of the conclusions (Section 5) and on the conicity
robustness of s4-s6 (Fig. 12), checked on the typical sets' indices.

Each rule is one registered function of
:class:`~robusthunt.paper.rules.sets_evidence.SetsEvidence` (see
:mod:`robusthunt.paper.rules.registry`); where a statement is about Table 3 it is also
checked on the published values.  They register before those of
:mod:`robusthunt.paper.rules.sets`, in the paper's order.
"""
from __future__ import annotations

from ...names import INDEX_NAMES, INDEX_TEX
from ..latex import fmt
from .registry import NOT, PARTLY, REPRODUCED, Finding, grade, rule, set_symbol
from .sets_evidence import (
    GROUP,
    SetsEvidence,
    both_hold_text,
    group,
    mean,
)


# ------------------------------------------------------------------------ Table 3
@rule("setsPass", GROUP, "4, Table 3", "The six typical sets satisfy all thresholds of Table 1 "
      "(they were picked among passing designs).", "how many sets pass every Table 1 range with our indices")
def sets_pass(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: the six typical sets satisfy every Table 1 threshold.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    failing = {s: [INDEX_TEX[i] for i in INDEX_NAMES if not ev.thresholds[i].passes([ours[s][i]])[0]] for s in ev.sets}
    n_pass = sum(not f for f in failing.values())
    detail = "" if n_pass == len(ev.sets) else "; failing: " + "; ".join(
        f"{set_symbol(s)} ({', '.join(f)})" for s, f in failing.items() if f)
    return Finding(f"{n_pass} of {len(ev.sets)} pass with our indices{detail}.", grade(n_pass, len(ev.sets)))


@rule("sTwoVsThree", GROUP, "4, Table 3", r"Compared with $s_3$, $s_2$ has the better low-conicity "
      r"stability but the worse conicity robustness.", "both comparisons hold with our indices")
def s_two_vs_three(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: s2 has better low-conicity stability but worse conicity robustness than s3.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    flags = ev.both(lambda T: (T["s2"]["zeta_low"] < T["s3"]["zeta_low"],
                               T["s2"]["std_lambda"] > T["s3"]["std_lambda"]))
    return Finding(rf"$\zeta_{{low}}$ {fmt(ours['s2']['zeta_low'], 3)} vs {fmt(ours['s3']['zeta_low'], 3)}; "
                   rf"$\mathrm{{std}}(\zeta_\lambda)$ {fmt(ours['s2']['std_lambda'], 3)} vs "
                   rf"{fmt(ours['s3']['std_lambda'], 3)} (both hold: "
                   rf"{both_hold_text((all(flags[0]), all(flags[1])))}).",
                   grade(sum(flags[0]), 2))


@rule("sSixVsFive", GROUP, "4, Table 3", r"$s_6$ (smaller $k_{px}$) has better low- and normal-conicity "
      r"stability than $s_5$.", "both comparisons hold with our indices")
def s_six_vs_five(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: s6 (smaller kpx) is more stable at low and normal conicity than s5.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    flags = ev.both(lambda T: (T["s6"]["zeta_low"] < T["s5"]["zeta_low"], T["s6"]["zeta_norm"] < T["s5"]["zeta_norm"]))
    return Finding(rf"$\zeta_{{low}}$ {fmt(ours['s6']['zeta_low'], 3)} vs {fmt(ours['s5']['zeta_low'], 3)}; "
                   rf"$\zeta_{{norm}}$ {fmt(ours['s6']['zeta_norm'], 3)} vs {fmt(ours['s5']['zeta_norm'], 3)} "
                   f"(both hold: {both_hold_text((all(flags[0]), all(flags[1])))}).", grade(sum(flags[0]), 2))


@rule("typesTradeOff", GROUP, "4, Table 3", r"Type 1 ($s_2$, $s_3$) buys a larger stability margin, "
      r"Type 2 ($s_5$, $s_6$) a better conicity robustness.",
      "Type 1's mean zeta_norm below Type 2's, Type 2's mean std_lambda below Type 1's")
def types_trade_off(ev: SetsEvidence) -> Finding:
    """Section 4, Table 3: Type 1 buys stability margin, Type 2 conicity robustness.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    t1, t2 = group("type1"), group("type2")
    flags = ev.both(lambda T: (mean(T, t1, "zeta_norm") < mean(T, t2, "zeta_norm"),
                               mean(T, t2, "std_lambda") < mean(T, t1, "std_lambda")))
    return Finding(rf"mean $\zeta_{{norm}}$ Type 1 {fmt(mean(ours, t1, 'zeta_norm'), 3)}, Type 2 "
                   rf"{fmt(mean(ours, t2, 'zeta_norm'), 3)}; mean $\mathrm{{std}}(\zeta_\lambda)$ Type 1 "
                   rf"{fmt(mean(ours, t1, 'std_lambda'), 3)}, Type 2 {fmt(mean(ours, t2, 'std_lambda'), 3)} "
                   f"(both hold: {both_hold_text((all(flags[0]), all(flags[1])))}).", grade(sum(flags[0]), 2))


@rule("typeOneLowConicity", GROUP, "5", r"Type 1 has the better low-conicity stability.",
      "Type 1's mean zeta_low below Type 2's")
def type_one_low_conicity(ev: SetsEvidence) -> Finding:
    """Section 5: Type 1 has the better low-conicity stability.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    t1, t2 = group("type1"), group("type2")
    flags = ev.both(lambda T: (mean(T, t1, "zeta_low") < mean(T, t2, "zeta_low"),))
    return Finding(rf"mean $\zeta_{{low}}$ Type 1 {fmt(mean(ours, t1, 'zeta_low'), 3)}, Type 2 "
                   rf"{fmt(mean(ours, t2, 'zeta_low'), 3)} ({both_hold_text((flags[0][0], flags[1][0]))}).",
                   REPRODUCED if flags[0][0] else NOT)


@rule("bothTypesRobust", GROUP, "5", r"Both types achieve a good suspension-parameter robustness.",
      "how many of the four sets of both types have std_par within Table 1")
def both_types_robust(ev: SetsEvidence) -> Finding:
    """Section 5: both types achieve a good suspension-parameter robustness.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, published = ev.by_set
    typed = group("type1") + group("type2")
    limit = ev.thresholds["std_par"].max
    n_ours = sum(ours[s]["std_par"] <= limit for s in typed)
    n_published = sum(published[s]["std_par"] <= limit for s in typed)
    names = ", ".join(f"s_{s[1:]}" for s in typed)
    return Finding(rf"{n_ours} of the {len(typed)} sets ${names}$ have $\mathrm{{std}}(\zeta_{{par}}) \leq$ "
                   rf"{fmt(limit, 3)} (paper's Table 3: {n_published} of {len(typed)}); ours: "
                   + ", ".join(fmt(ours[s]["std_par"], 3) for s in typed) + ".", grade(n_ours, len(typed)))


@rule("setsFourToSix", GROUP, "4, Fig. 12", r"$s_4$, $s_5$ and $s_6$ are the least affected by conicity.",
      "the largest std_lambda of s4-s6 below the smallest of s1-s3 (lower mean: partly)")
def sets_four_to_six(ev: SetsEvidence) -> Finding:
    """Section 4, Fig. 12: s4, s5 and s6 are the least affected by conicity.

    Parameters
    ----------
    ev : SetsEvidence
        The typical sets' indices, loci and maps.

    Returns
    -------
    Finding
        What was found (LaTeX text) and the verdict.
    """
    ours, _ = ev.by_set
    robust, others = group("conicity_robust"), group("others")
    flags = ev.both(lambda T: (max(T[s]["std_lambda"] for s in robust) < min(T[s]["std_lambda"] for s in others),))
    verdict = (REPRODUCED if flags[0][0] else
               PARTLY if mean(ours, robust, "std_lambda") < mean(ours, others, "std_lambda") else NOT)
    return Finding(r"$\mathrm{std}(\zeta_\lambda)$ $s_1$--$s_6$: "
                   + ", ".join(fmt(ours[s]["std_lambda"], 3) for s in ev.sets)
                   + rf" (max of $s_4$--$s_6$ below min of $s_1$--$s_3$: "
                     rf"{both_hold_text((flags[0][0], flags[1][0]))}).",
                   verdict)
