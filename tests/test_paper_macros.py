"""What notebooks 02 and 03 used to compute inline (issue 14, point 6), now in robusthunt.paper:
the count verdict rows, the designs of each condition, the interval counts of Figs. 4/5/10
and the macros of the design search and of the matching rules.  Expectations are hand
counts of small synthetic searches, not outputs of the code under test."""
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from robusthunt.analysis import models, verdicts
from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.thresholds import SingleIndexCondition, load_thresholds
from robusthunt.names import PARAMETER_NAMES
from robusthunt.paper import macros
from robusthunt.paper import rules as rulebook
from robusthunt.paper.cache import SearchResult
from robusthunt.paper.rules.registry import RuleCheck

CONDITIONS = [SingleIndexCondition(1, "First Condition", "zeta_low", -0.40, -0.25),
              SingleIndexCondition(2, "Second Condition", "std_par", -math.inf, 0.035),
              SingleIndexCondition(3, "Third Condition", "std_lambda", -math.inf, 0.055)]
SETTINGS = models.load("identified").settings
PAPER_COUNTS = pd.DataFrame({"condition": [1, 2, 3], "paper_count": [39, 49, 137], "figure": ["7", "8", "9"]})


def passing_designs() -> pd.DataFrame:
    """Five passing designs: zeta_low in First for rows 0, 1; std_par <= 0.035 for rows 1-3;
    std_lambda <= 0.055 for row 4 only."""
    return pd.DataFrame({"zeta_low": [-0.30, -0.26, -0.20, -0.10, -0.41],
                         "zeta_norm": [0.1] * 5,
                         "std_par": [0.050, 0.030, 0.035, 0.010, 0.040],
                         "std_lambda": [0.060, 0.070, 0.056, 0.080, 0.050]})


def test_condition_groups_by_hand():
    groups = rulebook.condition_groups(passing_designs(), CONDITIONS)
    assert {k: list(g.index) for k, g in groups.items()} == {1: [0, 1], 2: [1, 2, 3], 3: [4]}


def test_count_rows_scale_to_the_papers_sample():
    groups = rulebook.condition_groups(passing_designs(), CONDITIONS)
    rows = verdicts.count_rows(CONDITIONS, groups, 1000, PAPER_COUNTS)
    assert [r["name"] for r in rows] == ["First Condition", "Second Condition", "Third Condition"]
    assert [(r["condition"], r["published"], r["ours"], r["n_sets"]) for r in rows] == [
        (1, 39, 2, 1000), (2, 49, 3, 1000), (3, 137, 1, 1000)]
    # 2, 3, 1 of 1,000 designs are 100, 150, 50 of 50,000
    assert [r["scaled"] for r in rows] == pytest.approx([100.0, 150.0, 50.0])
    assert [r["ratio"] for r in rows] == pytest.approx([100 / 39, 150 / 49, 50 / 137])
    # 50 of 137 is far below the paper's count; 100 of 39 far above
    assert rows[0]["verdict"] == verdicts.NOT and rows[2]["verdict"] == verdicts.NOT
    same = verdicts.count_rows(CONDITIONS, {1: range(39), 2: range(49), 3: range(137)}, 50_000, PAPER_COUNTS)
    assert [r["verdict"] for r in same] == [verdicts.REPRODUCED] * 3


def test_count_rows_names_a_condition_without_a_paper_count():
    with pytest.raises(ValueError, match="condition 3"):
        verdicts.count_rows(CONDITIONS, {1: [], 2: [], 3: []}, 10, PAPER_COUNTS.iloc[:2])


def test_interval_counts_place_each_design_in_its_cell():
    space = load_design_space()
    edges = np.asarray(space.edges, float)        # (6, 6): the interval edges of each parameter
    mid = (edges[:, :-1] + edges[:, 1:]) / 2      # (6, 5): the middle of each interval
    col = {p: j for j, p in enumerate(PARAMETER_NAMES)}

    def design(**interval):                        # interval numbers 1-5 per parameter, 3 elsewhere
        return [mid[j, interval.get(p, 3) - 1] for p, j in col.items()]

    rows = [design(kpx=1, csx=5, kncsx=2), design(kpx=1, csx=5, kncsx=2), design(kpx=4, csx=2, kncsx=5)]
    cube = rulebook.interval_counts(pd.DataFrame(rows, columns=list(PARAMETER_NAMES)), "kpx", "csx", "kncsx", space)
    assert cube.shape == (5, 5, 5) and cube.sum() == 3
    assert cube[1, 0, 4] == 2 and cube[4, 3, 1] == 1      # [kncsx - 1, kpx - 1, csx - 1]


def test_condition_word():
    assert [macros.condition_word(c) for c in CONDITIONS] == ["First", "Second", "Third"]


def test_run_note_only_for_a_reduced_search():
    assert macros.run_note(50_000, 50_000) == ""
    note = macros.run_note(600, 50_000)
    assert note.startswith(r"\textbf{Quick build:}") and "600 designs" in note and r"50\,000" in note


def _search(n_passed: int, n: int) -> SearchResult:
    df = pd.DataFrame({"passed": [True] * n_passed + [False] * (n - n_passed)})
    return SearchResult(df, {"seed": 2023, "method": "lhs"}, Path("doe-0123abcd.parquet"), "cache", 90.0)


def test_search_macros():
    stages = pd.DataFrame({"stage": ["zeta_low", "zeta_norm"], "reached": [1200, 700], "passed": [700, 300]})
    m = macros.search_macros(_search(300, 1200), stages, load_thresholds(), SETTINGS, 50_000)
    assert (m["nSets"], m["nPassed"], m["passPercent"], m["searchSeed"]) == (r"1\,200", "300", "25.0", "2023")
    assert (m["quickRun"], m["searchMinutes"], m["samplingMethod"], m["searchKey"]) == (
        "yes", "1.5", "lhs", r"doe-0123abcd")
    assert (m["reachedZetaLow"], m["passedAtZetaNorm"], m["paperNSets"]) == (r"1\,200", "300", r"50\,000")
    assert m["runNote"] == macros.run_note(1200, 50_000) != ""
    assert macros.search_macros(_search(10, 50_000), stages, load_thresholds(), SETTINGS,
                                50_000)["runNote"] == ""


def test_matching_macros():
    passed = passing_designs()
    groups = rulebook.condition_groups(passed, CONDITIONS)
    rows = verdicts.count_rows(CONDITIONS, groups, 1000, PAPER_COUNTS)
    poly = pd.DataFrame([[1, 2, 3, 4, 5, 1, 7], [2, 2, 2, 2, 2, 2, 3]], columns=[*PARAMETER_NAMES, "count"])
    rules = [RuleCheck("a", "s", "x", "y", verdicts.REPRODUCED), RuleCheck("b", "s", "x", "y", verdicts.NOT),
             RuleCheck("c", "s", "x", "y", verdicts.NOT)]
    handbook = {"counts": {"first": 12, "second": 3400}, "stages": {"std_par": 800},
                "run": {"n_sets": 50_000, "commit": "abc1234"}, "rules_search": {"reproduced": 9, "total": 14}}
    m = macros.matching_macros(passed, poly, CONDITIONS, rows, rules, handbook)
    assert (m["nPassedThree"], m["nPolylines"], m["topPolylineCount"], m["topPolyline"]) == (
        "5", "2", "7", "(1, 2, 3, 4, 5, 1)")
    assert (m["countFirst"], m["countSecond"], m["countThird"]) == ("2", "3", "1")
    assert (m["paperCountThird"], m["scaledCountSecond"], m["countRatioFirst"]) == ("137", "150", "2.6")
    assert (m["hbCountFirst"], m["hbCountSecond"], m["hbPassed"], m["hbCommit"]) == ("12", r"3\,400", "800", "abc1234")
    assert (m["nRulesSearch"], m["nRulesSearchReproduced"], m["nRulesSearchPartly"], m["nRulesSearchNot"]) == (
        "3", "1", "0", "2")
    assert (m["condOne"], m["condTwo"]) == (r"[$-$0.40, $-$0.25]", r"$\leq$ 0.035")
    empty = macros.matching_macros(passed.iloc[:0], poly.iloc[:0], CONDITIONS, rows, rules, handbook)
    assert (empty["topPolyline"], empty["topPolylineCount"], empty["nPolylines"]) == ("n/a", "0", "0")
