"""The forensics' prose written by code (robusthunt.paper.forensics_tex.tightening_text): it
quotes the tightening where every typical set passes Table 1, and says why there is none
where a set fails (no "a factor of n/a")."""
import math

import pandas as pd

from robusthunt import forensics
from robusthunt.paper import forensics_tex

NAMES = ["First Condition", "Second Condition", "Third Condition"]


def hand(table1_pass: list[bool], factors=(0.5, 0.7, 0.6)) -> forensics.Forensics:
    membership = pd.DataFrame({"set": [f"s{k}" for k in range(1, 7)], "table1": table1_pass,
                               "own": [True] * 6})
    finite = all(table1_pass)
    tight = pd.DataFrame({"name": NAMES, "factor_min": list(factors) if finite else [math.nan] * 3,
                          "binding_set": ["s2", "s4", "s6"], "binding_index": ["zeta_norm", "std_lambda", "zeta_low"],
                          "count_at_one": [400, 500, 600],
                          "count_at_min": [11, 222, 33] if finite else [math.nan] * 3,
                          "count_envelope": [7, 8, 9] if finite else [math.nan] * 3})
    empty = pd.DataFrame()
    return forensics.Forensics(50_000, empty, empty, empty, empty, empty, empty, {}, empty, membership, empty, {},
                               tight, empty, {})


def test_every_set_passes_the_tightening_is_quoted():
    text = forensics_tex.tightening_text(hand([True] * 6))
    assert "n/a" not in text and "nan" not in text
    assert "down to a factor of 0.700 for the Second Condition" in text     # the largest count left: 222
    assert "$s_{4}$'s" in text and "where 222 designs remain" in text
    assert "First and Third counts reach 11 and 33 (factors 0.500, 0.600)" in text
    assert "leaves 7, 8, 9 designs" in text


def test_a_failing_set_is_named_instead_of_a_factor():
    text = forensics_tex.tightening_text(hand([True, True, False, True, False, True]))
    assert "n/a" not in text and "nan" not in text and "factor of" not in text
    assert "4 of them pass Table~1 without it (failing: $s_{3}$, $s_{5}$)" in text
