"""robusthunt.paper: notebook parameters, the search cache, numbers.tex, LaTeX tables, verdicts, rules."""
import math
import tomllib

import numpy as np
import pandas as pd
import pytest

from robusthunt import names, paths
from robusthunt.analysis import table3, verdicts
from robusthunt.analysis.designspace import load_design_space
from robusthunt.analysis.indices import IndexSettings
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.model import units
from robusthunt.paper import cache, latex, tables
from robusthunt.paper import params as parameters
from robusthunt.paper import rules as rulebook
from robusthunt.search import discrete, doe

SPEC03 = parameters.PARAMETERS["03_matching_rules"]


def namespace(notebook="03_matching_rules", **over):
    """A notebook namespace with every parameter at its notebook default, plus overrides."""
    defaults = {"quick": False, "output_dir": "paper", "model_name": "physical", "force": False, "results_dir": None,
                "n_sets": None, "quick_n_sets": None, "allow_new_search": False,
                "seed": None, "method": "random", "workers": None, "progress": True, "nominal_design": None,
                "nominal_speed_kmh": 350.0, "nominal_conicity": 0.17, "locus_conicity": 0.17,
                "locus_speed_min_kmh": 20.0, "locus_speed_max_kmh": 800.0, "locus_n_speeds": 40,
                "locus_speed_kmh": 350.0, "locus_conicity_min": 0.02, "locus_conicity_max": 0.5,
                "locus_n_conicities": 25, "map_speed_min_kmh": 100.0, "map_speed_max_kmh": 600.0, "map_n_speeds": 26,
                "map_conicity_min": 0.02, "map_conicity_max": 0.5, "map_n_conicities": 25,
                "critical_conicities": [0.05, 0.17, 0.3], "f_max_hz": 15.0}
    ns = {k: defaults.get(k) for k in parameters.PARAMETERS[notebook]}
    ns.update(over)
    ns.update({"_before": None, "_i3": "", "In": [], "np": np})
    return ns


BEFORE = {"_before", "_i3", "In", "np"}


# ---------------------------------------------------------------------------- parameters
def test_defaults_validate_and_resolve_to_data():
    p = parameters.check_parameters(namespace(), "03_matching_rules", before=BEFORE)
    th = parameters.search_thresholds(p, load_thresholds())
    base = load_thresholds()
    assert all((th[i].min, th[i].max) == (base[i].min, base[i].max) for i in names.INDEX_NAMES)
    assert [(c.min, c.max) for c in parameters.condition_list(p)] == [(c.min, c.max) for c in load_conditions()]
    # seed, quick_n_sets and the paper's size come from the paper's search file (read here with tomllib)
    paper = tomllib.loads(paths.PAPER_SEARCH.read_text(encoding="utf-8"))
    assert (p["seed"], p["quick_n_sets"]) == (paper["seed"], paper["quick_n_sets"])
    assert parameters.effective_n_sets(p) == paper["n_sets"] == 50_000
    assert parameters.effective_n_sets({**p, "quick": True}) == paper["quick_n_sets"]
    assert parameters.effective_n_sets({**p, "quick": True, "n_sets": 77}) == 77


@pytest.mark.parametrize("notebook", ["02_design_process", "03_matching_rules"])
def test_seed_and_quick_size_left_none_take_the_data_file_and_a_given_value_wins(notebook, monkeypatch):
    # allow_new_search: another seed is a new paper-size search (refused without it); nothing runs here
    given = parameters.check_parameters(namespace(notebook, seed=7, quick_n_sets="40", allow_new_search=True), notebook,
                                        before=BEFORE)
    assert (given["seed"], given["quick_n_sets"]) == (7, 40)
    assert parameters.effective_n_sets({**given, "quick": True}) == 40
    # another data file: the values left None follow it (SEARCH_DEFAULTS is read from data/ at import)
    monkeypatch.setitem(parameters.SEARCH_DEFAULTS, "seed", 11)
    monkeypatch.setitem(parameters.SEARCH_DEFAULTS, "quick_n_sets", 33)
    p = parameters.check_parameters(namespace(notebook, allow_new_search=True), notebook, before=BEFORE)
    assert (p["seed"], p["quick_n_sets"]) == (11, 33)
    with pytest.raises(parameters.ParameterError, match="'quick_n_sets' must be an integer >= 1"):
        parameters.check_parameters(namespace(notebook, quick_n_sets=0), notebook, before=BEFORE)


def test_unknown_parameter_is_named_with_a_suggestion():
    ns = namespace(zeta_lo_max=-0.3)
    with pytest.raises(parameters.ParameterError,
                       match=r"unknown parameter 'zeta_lo_max' \(did you mean 'zeta_low_max'\?\)"):
        parameters.check_parameters(ns, "03_matching_rules", before=BEFORE)


def test_parameter_of_another_notebook_is_unknown():
    ns = namespace("01_vehicle_model", n_sets=100)
    with pytest.raises(parameters.ParameterError, match="unknown parameter 'n_sets'.*01_vehicle_model"):
        parameters.check_parameters(ns, "01_vehicle_model", before=BEFORE)


def test_upside_down_threshold_after_defaults():
    # only the min is given: the max comes from robusthunt/data/paper/thresholds.csv (0.05)
    with pytest.raises(parameters.ParameterError, match=r"zeta_low is upside down: min 0.1 > max 0.05"):
        parameters.check_parameters(namespace(zeta_low_min=0.1), "03_matching_rules", before=BEFORE)
    with pytest.raises(parameters.ParameterError, match="First Condition.*upside down"):
        parameters.check_parameters(namespace(cond1_zeta_low_min=-0.2, cond1_zeta_low_max=-0.3), "03_matching_rules",
                                before=BEFORE)


@pytest.mark.parametrize("name,value,msg", [
    ("n_sets", -5, "integer >= 1"), ("n_sets", 2.5, "integer >= 1"), ("quick", "maybe", "True or False"),
    ("seed", -1, "integer >= 0"), ("zeta_norm_max", "abc", "finite number"), ("method", "grid", "'random'"),
    ("output_dir", 3, "folder path"),
])
def test_bad_values(name, value, msg):
    with pytest.raises(parameters.ParameterError, match=msg):
        parameters.check_parameters(namespace(**{name: value}), "03_matching_rules", before=BEFORE)


def test_papermill_style_strings_are_converted():
    p = parameters.check_parameters(namespace(quick="True", n_sets="1000", zeta_low_max="-0.3"), "03_matching_rules",
                                before=BEFORE)
    assert p["quick"] is True and p["n_sets"] == 1000 and p["zeta_low_max"] == -0.3
    p4 = parameters.check_parameters(namespace("04_stability_analysis", critical_conicities="0.05, 0.2"),
                                 "04_stability_analysis", before=BEFORE)
    assert p4["critical_conicities"] == [0.05, 0.2]
    with pytest.raises(parameters.ParameterError, match="map_speed_min_kmh"):
        parameters.check_parameters(namespace("04_stability_analysis", map_speed_min_kmh=700.0),
                                    "04_stability_analysis",
                                before=BEFORE)
    with pytest.raises(parameters.ParameterError, match="6 numbers"):
        parameters.check_parameters(namespace("01_vehicle_model", nominal_design=[1, 2, 3]), "01_vehicle_model",
                                before=BEFORE)


def test_threshold_override_only_changes_what_is_given():
    th = parameters.search_thresholds({"zeta_low_max": -0.30, "std_par_max": 0.04}, load_thresholds())
    base = load_thresholds()
    assert (th["zeta_low"].min, th["zeta_low"].max) == (base["zeta_low"].min, -0.30)
    assert th["std_par"].max == 0.04 and th["zeta_norm"] == base["zeta_norm"]


# ---------------------------------------------------------------------------- numbers.tex
def test_macro_names():
    assert latex.macro_key("zetaLow", "s1") == "zetaLowSOne"
    assert latex.macro_key("count", "First") == "countFirst"
    assert latex.macro_key("thr", "std_lambda", "max") == "thrStdLambdaMax"
    for bad in ("a1", "with_underscore", "", "x y"):
        with pytest.raises(ValueError):
            latex.check_macro_name(bad)


def test_fmt():
    assert latex.fmt(-0.25, 2) == "$-$0.25"
    assert latex.fmt(50000) == r"50\,000"
    assert latex.fmt(0.0449, 3) == "0.045"
    assert latex.fmt(float("nan")) == "n/a"
    assert latex.fmt(math.inf) == r"$\infty$"
    assert latex.fmt(0.5, 2, signed=True) == "+0.50"
    assert latex.fmt_bound(-0.40) == "$-$0.40" and latex.fmt_bound(0.045) == "0.045"


def test_numbers_fragments_merge_and_refuse_duplicates(tmp_path):
    latex.update_numbers(tmp_path, "01", {"nStates": "42", "aValue": "$-$0.1"})
    path = latex.update_numbers(tmp_path, "02", {"nSets": r"50\,000"})
    assert latex.parse_numbers(path) == {"nStates": "42", "aValue": "$-$0.1", "nSets": r"50\,000"}
    text = path.read_text()
    assert r"\newcommand{\nSets}{50\,000}" in text and text.index("notebook 01") < text.index("notebook 02")
    # a re-run replaces its own fragment
    latex.update_numbers(tmp_path, "02", {"nSets": "600"})
    assert latex.parse_numbers(path)["nSets"] == "600"
    with pytest.raises(ValueError, match=r"nStates.*01.*03"):
        latex.update_numbers(tmp_path, "03", {"nStates": "1"})
    with pytest.raises(TypeError):
        latex.update_numbers(tmp_path, "04", {"x": 1.0})


# ---------------------------------------------------------------------------- tables
def test_latex_table_shape_and_escape():
    t = latex.latex_table(["a", "b"], [["1", "2"], ["3", "4"]], "lr", caption="C", label="tab:x")
    assert r"\toprule" in t and r"\bottomrule" in t and "1 & 2 \\\\" in t and r"\label{tab:x}" in t
    with pytest.raises(ValueError, match="2 columns"):
        latex.latex_table(["a", "b"], [["1"]], "lr")
    long = latex.latex_table(["a"], [["x"]] * 3, r"p{3cm}", long=True, midrules_after=[0])
    assert r"\begin{longtable}" in long and r"\endhead" in long and long.count(r"\midrule") == 3
    assert latex.tex_escape("50% a_b & c~") == r"50\% a\_b \& c\textasciitilde{}"


def test_table1_and_table2_from_data():
    th = load_thresholds()
    t1 = tables.table1_tex(th, paper=th)
    assert "[$-$0.40, 0.05]" in t1 and r"$\leq$ 0.045" in t1 and "Paper" not in t1
    t1b = tables.table1_tex(th.override({"zeta_low": (-0.4, -0.3)}), paper=th)
    assert "Paper" in t1b and "[$-$0.40, $-$0.30]" in t1b
    t2 = tables.table2_tex(load_design_space())
    assert "300--1240" in t2 and "21--25" in t2


# ---------------------------------------------------------------------------- verdicts
def test_value_and_count_verdicts():
    assert verdicts.value_verdict(-0.26, -0.25, 0.03) == verdicts.REPRODUCED
    assert verdicts.value_verdict(-0.30, -0.25, 0.03) == verdicts.PARTLY
    assert verdicts.value_verdict(-0.40, -0.25, 0.03) == verdicts.NOT
    assert verdicts.value_verdict(float("nan"), -0.25, 0.03) == verdicts.NOT
    scaled, ratio, v = verdicts.count_verdict(39, 50_000, 39)
    assert (scaled, ratio, v) == (39, 1.0, verdicts.REPRODUCED)
    assert verdicts.count_verdict(60, 1000, 39)[2] == verdicts.NOT      # 3000 per 50,000
    assert verdicts.count_verdict(1, 1000, 39)[2] == verdicts.REPRODUCED  # 50 per 50,000: ratio 1.28
    assert verdicts.count_verdict(1, 700, 39)[2] == verdicts.PARTLY       # 71 per 50,000: ratio 1.83
    assert verdicts.count_verdict(2, 1000, 39)[2] == verdicts.NOT         # ratio 2.56


def test_table3_frame_and_report():
    pub = pd.DataFrame({"set": ["s1"], "zeta_low": [-0.25], "zeta_norm": [-0.24], "std_par": [0.04],
                        "std_lambda": [0.11]})
    ours = pd.DataFrame({"zeta_low": [-0.26], "zeta_norm": [-0.30], "std_par": [0.07], "std_lambda": [0.11]})
    f = table3.compare(ours, pub)
    assert list(f["verdict"]) == [verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT, verdicts.REPRODUCED]
    assert f["difference"].iloc[1] == pytest.approx(-0.06)
    tex = tables.table3_report_tex(f)
    assert tex.count("reproduced}") == 3 and "$-$0.060" in tex


# ---------------------------------------------------------------------------- search cache
def test_refilter_equals_a_fresh_search_with_narrower_thresholds(tmp_path):
    wide = load_thresholds()
    narrow = wide.override({"zeta_norm": (-0.22, -0.15), "std_par": (-math.inf, 0.040)})
    a = cache.cached_search(16, 5, wide, tmp_path, progress=False)
    assert a.source == "computed" and a.path.parent == tmp_path
    again = cache.cached_search(16, 5, wide, tmp_path, progress=False)
    assert again.source == "cache" and again.results.equals(a.results)
    b = cache.cached_search(16, 5, narrow, tmp_path, progress=False)
    assert b.source.startswith("cache (refiltered")
    fresh = doe.run(n_sets=16, seed=5, thresholds=narrow, progress=False)
    assert list(b.results["passed"]) == list(fresh["passed"])
    # a wider range cannot be answered from the stored run: a new search is run
    wider = wide.override({"std_par": (-math.inf, 0.06)})
    c = cache.cached_search(16, 5, wider, tmp_path, progress=False)
    assert c.source == "computed" and c.passed.shape[0] >= a.passed.shape[0]


SMALL_SETTINGS = IndexSettings(n_par=24, n_conicities=6)


def _refiltered_and_fresh(narrow_ranges):
    """A 300-design run at Table 1, refiltered to narrower ranges, and a fresh run at them."""
    wide = load_thresholds()
    narrow = wide.override(narrow_ranges)
    stored = doe.run(n_sets=300, seed=11, thresholds=wide, settings=SMALL_SETTINGS, progress=False)
    fresh = doe.run(n_sets=300, seed=11, thresholds=narrow, settings=SMALL_SETTINGS, progress=False)
    return cache.refilter(stored, narrow), fresh, narrow


def test_refilter_recomputes_failed_at_and_stages_like_a_fresh_run():
    # narrower ranges on the first three stages: every column equals the fresh run's
    refiltered, fresh, _ = _refiltered_and_fresh({"zeta_low": (-0.40, -0.05), "zeta_norm": (-0.22, -0.15),
                                                  "std_lambda": (-math.inf, 0.10)})
    pd.testing.assert_frame_equal(refiltered.reset_index(drop=True), fresh.reset_index(drop=True), check_exact=True)
    pd.testing.assert_frame_equal(discrete.stage_counts(refiltered), discrete.stage_counts(fresh))


def test_refilter_with_a_narrower_std_par_limit():
    refiltered, fresh, narrow = _refiltered_and_fresh({"std_par": (-math.inf, 0.035), "zeta_norm": (-0.24, -0.15)})
    for col in ("passed", "failed_at"):
        assert list(refiltered[col]) == list(fresh[col]), col
    pd.testing.assert_frame_equal(discrete.stage_counts(refiltered), discrete.stage_counts(fresh))
    # every column equal, except the std_par value of a design that fails there: the stored one was
    # computed under the wider limit (a fresh run's early rejection may stop sooner); both exceed the limit
    at_par = (fresh["failed_at"] == "std_par").to_numpy()
    others = [c for c in doe.COLUMNS if c not in ("std_par", "std_par_n")]
    pd.testing.assert_frame_equal(refiltered[others], fresh[others], check_exact=True)
    pd.testing.assert_frame_equal(refiltered.loc[~at_par, ["std_par", "std_par_n"]],
                                  fresh.loc[~at_par, ["std_par", "std_par_n"]], check_exact=True)
    limit = narrow["std_par"].max
    assert (refiltered.loc[at_par, "std_par"] > limit).all() and (fresh.loc[at_par, "std_par"] > limit).all()


@pytest.mark.parametrize("name,value", [("std_par_max", -0.01), ("std_lambda_max", -1.0), ("zeta_low_min", -1.5),
                                        ("zeta_norm_max", 1.2), ("cond2_std_par_max", -0.1),
                                        ("cond1_zeta_low_min", -2.0)])
def test_parameter_outside_the_meaningful_range_is_refused(name, value):
    with pytest.raises(parameters.ParameterError,
                       match=rf"parameter '{name}' \({value}\) is outside the meaningful range"):
        parameters.check_parameters(namespace(**{name: value}), "03_matching_rules", before=BEFORE)


def test_verdict_criteria_each_have_a_reason():
    c = verdicts.criteria()
    assert c["table3"]["tolerance"] == {"zeta_low": 0.03, "zeta_norm": 0.03, "std_par": 0.01, "std_lambda": 0.02}
    assert all(str(t.get("reason", "")).strip() for k, t in c.items() if k != "rules")
    assert all(str(t.get("reason", "")).strip() for t in c["rules"].values())


def test_every_rule_is_registered_with_statement_and_criterion():
    reg = rulebook.REGISTRY
    assert sum(r.group == "search" for r in reg.values()) == 19      # 18 + the stand-in for an empty condition
    assert sum(r.group == "sets" for r in reg.values()) == 16
    for key, r in reg.items():
        assert r.key == key and r.where and r.criterion and r.statement


# ---------------------------------------------------------------------------- rules
def _designs_from_bins(bins, rng):
    """Designs (paper units) inside the given Table 2 intervals (n, 6) ints 1-5."""
    e = load_design_space().edges
    b = np.asarray(bins)
    u = rng.uniform(0.1, 0.9, b.shape)
    lo = np.take_along_axis(e, (b - 1).T, axis=1).T
    hi = np.take_along_axis(e, b.T, axis=1).T
    return lo + u * (hi - lo)


def _frame(designs, **indices):
    df = pd.DataFrame(designs, columns=list(units.DESIGN_COLUMNS))
    for k, v in indices.items():
        df[k] = v
    return df


def test_rules_follow_the_data():
    rng = np.random.default_rng(1)
    n = 200
    bins = rng.integers(1, 6, (n, 6))
    # "good" data: csx in Min for every design of the Third Condition, kncsx mostly Min
    bins[:, 4] = np.where(rng.random(n) < 0.6, 1, bins[:, 4])
    d = _designs_from_bins(bins, rng)
    std_lambda = np.where(bins[:, 2] == 1, 0.04, 0.10)
    df = _frame(d, zeta_low=rng.uniform(-0.4, 0.0, n), zeta_norm=rng.uniform(-0.25, -0.15, n),
                std_par=rng.uniform(0.02, 0.045, n), std_lambda=std_lambda)
    conds = load_conditions()
    rules = {r.key: r for r in rulebook.rule_checks_search(df, conds, load_design_space())}
    assert rules["thirdCsxMin"].verdict == verdicts.REPRODUCED
    assert rules["kncsxFewer"].verdict in (verdicts.REPRODUCED, verdicts.PARTLY)
    # the opposite: csx never in Min among Third-Condition designs
    df2 = df.assign(std_lambda=np.where(bins[:, 2] == 5, 0.04, 0.10))
    rules2 = {r.key: r for r in rulebook.rule_checks_search(df2, conds, load_design_space())}
    assert rules2["thirdCsxMin"].verdict == verdicts.NOT
    assert "0\\,\\%" in rules2["thirdCsxMin"].evidence
    # a negative kncsx-kpx correlation is detected, a positive one is not taken for it
    kn = rng.uniform(5, 25, n)
    neg = df.assign(kncsx=kn, kpx=100 - 3.5 * (kn - 5) + rng.normal(0, 3, n).clip(-9, 9),
                    csx=5000 - 200 * (kn - 5) + rng.normal(0, 50, n))
    pos = neg.assign(kpx=10 + 3.5 * (kn - 5), csx=300 + 200 * (kn - 5))
    r_neg = {r.key: r for r in rulebook.rule_checks_search(neg, conds, load_design_space())}["kncsxLongitudinal"]
    r_pos = {r.key: r for r in rulebook.rule_checks_search(pos, conds, load_design_space())}["kncsxLongitudinal"]
    assert r_neg.verdict == verdicts.REPRODUCED and r_pos.verdict == verdicts.NOT
    # the zeta_low / std_lambda conflict of Section 3.2
    zl = rng.uniform(-0.4, 0.0, n)
    conflict = df.assign(zeta_low=zl, std_lambda=0.1 - 0.2 * zl + rng.normal(0, 0.01, n))
    agree = df.assign(zeta_low=zl, std_lambda=0.1 + 0.2 * zl + rng.normal(0, 0.01, n))
    def get(d):
        return {r.key: r for r in rulebook.rule_checks_search(d, conds,
                                                                       load_design_space())}["lowVsLambda"].verdict
    assert get(conflict) == verdicts.REPRODUCED and get(agree) == verdicts.NOT


def test_rules_with_an_empty_condition_do_not_crash():
    rng = np.random.default_rng(2)
    bins = rng.integers(1, 6, (30, 6))
    df = _frame(_designs_from_bins(bins, rng), zeta_low=np.full(30, -0.1), zeta_norm=np.full(30, -0.2),
                std_par=np.full(30, 0.04), std_lambda=np.full(30, 0.1))
    rules = rulebook.rule_checks_search(df, load_conditions(), load_design_space())  # no First/Second/Third designs
    keys = {r.key: r for r in rules}
    assert keys["conditionsCompared"].verdict == verdicts.NOT
    assert keys["thirdCsxMin"].verdict == verdicts.NOT


def _locus(by, xs, zeta, freq):
    rows = []
    for x, z, f in zip(xs, zeta, freq):
        rows.append({"speed_kmh": x if by == "speed_kmh" else 350.0, "conicity": x if by == "conicity" else 0.17,
                     "mode": 0, "zeta": z, "freq_hz": f, "hunting": True})
    return pd.DataFrame(rows)


def test_set_rules_on_synthetic_sets():
    sets = ["s1", "s2", "s3", "s4", "s5", "s6"]
    pub = pd.read_csv("robusthunt/data/paper/table3.csv", comment="#")
    ours = pub[list(names.INDEX_NAMES)].copy()          # "ours" = the published values
    v = np.linspace(20, 800, 40)
    lam = np.linspace(0.02, 0.5, 25)
    down = _locus("speed_kmh", v, -0.2 - 0.0002 * v, np.full(40, 1.5))   # more stable with speed, 1.5 Hz
    up = _locus("speed_kmh", v, -0.3 + 0.0003 * v, np.full(40, 2.5))     # less stable, 2.5 Hz
    speed_loci = {s: (down if s in ("s2", "s3") else up) for s in sets}
    bowl = _locus("conicity", lam, (lam - 0.2) ** 2 - 0.2, np.full(25, 3.0))
    conicity_loci = {s: bowl for s in sets}
    mv, ml = np.linspace(100, 600, 6), np.linspace(0.02, 0.5, 25)
    maps = {s: np.tile((ml - 0.2) ** 2 - 0.2, (6, 1)) + np.linspace(0, 0.1, 6)[:, None] * ml for s in sets}
    rules = {r.key: r for r in rulebook.rule_checks_sets(ours, pub, load_thresholds(), speed_loci, conicity_loci,
                                                       maps, mv, ml)}
    assert rules["speedLoci"].verdict == verdicts.REPRODUCED
    assert rules["conicityTurning"].verdict == verdicts.REPRODUCED
    assert rules["sTwoVsThree"].verdict == verdicts.REPRODUCED     # holds in the published Table 3
    assert rules["setsPass"].verdict == verdicts.REPRODUCED
    assert rules["tooSmallConicity"].verdict == verdicts.REPRODUCED
    assert rules["speedEffectLowConicity"].verdict == verdicts.REPRODUCED
    assert rules["speedReducesDamping"].verdict == verdicts.PARTLY          # 4 of 6 sets lose damping with speed
    assert rules["criticalFrequency"].verdict == verdicts.NOT               # no synthetic locus becomes unstable
    # flip the speed trend: the rule must fail
    rules2 = {r.key: r for r in rulebook.rule_checks_sets(ours, pub, load_thresholds(),
                                                        {s: (up if s in ("s2", "s3") else down) for s in sets},
                                                        conicity_loci, maps, mv, ml)}
    assert rules2["speedLoci"].verdict == verdicts.NOT
