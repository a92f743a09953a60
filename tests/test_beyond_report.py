"""robusthunt.paper.beyond_report: notebook 05's run sizes and summaries."""
import math

import pandas as pd
import pytest

from robusthunt.paper import beyond_report as report
from robusthunt.paper.params import ParameterError

BASE = {"quick": False, "gsa_n": None, "gsa_std_par_samples": None, "check_n_designs": None, "pop_size": None,
        "n_gen": None, "moo_std_par_samples": None, "moo_seeds": [1, 2, 3], "doe_seeds": [7, 8, 9], "ks": None}


def test_run_sizes_full_quick_and_given():
    full = report.run_sizes(BASE, [39, 49, 137], 3)
    assert (full["gsa_n"], full["pop_size"], full["n_gen"], full["budget"]) == (512, 60, 50, 3000)
    assert full["ks"] == [39, 49, 137] and full["moo_seeds"] == [1, 2, 3]
    quick = report.run_sizes({**BASE, "quick": True}, [39, 49, 137], 3)
    assert (quick["gsa_n"], quick["budget"], quick["ks"], quick["doe_seeds"]) == (32, 16 * 6, [2, 2, 2], [7, 8])
    given = report.run_sizes({**BASE, "quick": True, "pop_size": 10, "ks": [1, 2, 3]}, [39, 49, 137], 3)
    assert given["pop_size"] == 10 and given["budget"] == 60 and given["ks"] == [1, 2, 3]


def test_run_sizes_refuses_a_k_per_condition_mismatch():
    with pytest.raises(ParameterError, match="'ks'.*3"):
        report.run_sizes({**BASE, "ks": [5, 5]}, [39, 49, 137], 3)


def test_runs_are_grouped_by_method_without_parsing_labels():
    methods = report.run_labels([1, 2], [5])
    assert methods == {"NSGA-II seed 1": "NSGA-II", "NSGA-II seed 2": "NSGA-II", "DOE seed 5": "DOE"}
    assert report.of_method(methods, "DOE") == ["DOE seed 5"]


def test_hypervolume_after_n_evaluations():
    curve = pd.DataFrame({"evaluation": [3, 10, 20], "hypervolume": [0.1, 0.25, 0.4]})
    assert report.hv_at(curve, 2) == 0.0          # before the first feasible design
    assert report.hv_at(curve, 10) == 0.25 and report.hv_at(curve, 19) == 0.25 and report.hv_at(curve, 99) == 0.4
    hv = report.hypervolumes({"a": curve, "b": curve.assign(hypervolume=[0.0, 0.0, 1.0])},
                             {"a": "NSGA-II", "b": "DOE"}, budget=20)
    assert hv["after the budget"] == {"NSGA-II": [0.4], "DOE": [1.0]}
    assert hv["after half the budget"] == {"NSGA-II": [0.25], "DOE": [0.0]}
    assert not math.isnan(hv["after the budget"]["DOE"][0])
