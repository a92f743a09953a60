"""Another model's shipped paper-size search, summarised for the three-model appendix table."""
import numpy as np
import pandas as pd
import pytest

from robusthunt import paths
from robusthunt.analysis import models
from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.artefacts import shipped
from robusthunt.paper import side_by_side

INDICES = ("zeta_low", "zeta_norm", "std_par", "std_lambda")


def _csv(name: str) -> pd.DataFrame:
    return pd.read_csv(paths.PAPER_DATA / name, comment="#")


def _within(values: pd.Series, lo, hi) -> np.ndarray:
    v = values.to_numpy(float)
    ok = np.isfinite(v)
    if pd.notna(lo):
        ok &= v >= float(lo)
    if pd.notna(hi):
        ok &= v <= float(hi)
    return ok


@pytest.fixture(scope="module")
def identified_summary():
    setup = models.load("identified")
    if shipped.lookup(shipped.paper_key(setup)) is None:
        pytest.skip("the identified model's paper-size search is not shipped")
    return side_by_side.search_summary(setup, load_thresholds(), load_conditions(), load_design_space())


def test_the_counts_are_those_of_the_raw_shipped_results_filtered_by_the_csv_files(identified_summary):
    # independent of the package's filter: the raw parquet, Table 1 and the conditions read as CSV
    raw = pd.read_parquet(shipped.lookup(shipped.paper_key(models.load("identified"))))
    table1 = _csv("thresholds.csv")
    ok = np.ones(len(raw), bool)
    for _, r in table1.iterrows():
        ok &= _within(raw[r["index"]], r["min"], r["max"])
    passed = raw[ok]
    assert identified_summary["n_sets"] == len(raw) == 50_000
    assert identified_summary["passed"] == len(passed)
    for _, c in _csv("single_index_conditions.csv").iterrows():
        assert identified_summary["counts"][int(c["condition"])] == int(_within(passed[c["index"]], c["min"],
                                                                                c["max"]).sum())
    assert sum(identified_summary["rules"].values()) == identified_summary["rules_total"] > 0


def test_macros_name_every_number(identified_summary):
    m = side_by_side.summary_macros("id", identified_summary)
    assert set(m) == {"idNSets", "idPassed", "idCountFirst", "idCountSecond", "idCountThird",
                      "idRulesSearchReproduced", "idRulesSearchTotal"}
    assert m["idCountFirst"] == f"{identified_summary['counts'][1]:,}".replace(",", r"\,")


def test_a_model_without_a_shipped_search_has_no_summary():
    # the handbook model's paper-size search is recorded, not shipped: nothing is computed for it
    setup = models.load("handbook")
    assert shipped.lookup(shipped.paper_key(setup)) is None
    assert side_by_side.search_summary(setup, load_thresholds(), load_conditions(), load_design_space()) is None
