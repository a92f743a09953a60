"""The paper pipeline end to end: every registered notebook (robusthunt.paper.outputs) through
papermill (quick parameters, in a temporary folder), their outputs, the numbers they quote
against the package, the PDF build, and early, clear failures on bad parameters.  Notebook 05
(beyond the paper) needs the extra `beyond` (SALib, pymoo), which the locked venv has.

The whole chain (the six notebooks, the PDF, every bad parameter through papermill) is the
``slow`` tier (``make test-all``); ``make test`` runs one bad parameter through papermill and
checks the others with the notebooks' own parameter checker (robusthunt.paper.params)."""
import ast
import re
import shutil
import subprocess
from pathlib import Path

import jupytext
import nbformat
import numpy as np
import pandas as pd
import papermill as pm
import pytest

import robusthunt as rh
import test_manuscript
from robusthunt import paths
from robusthunt.model import statespace, units
from robusthunt.paper import latex, outputs
from robusthunt.paper import params as parameters
from robusthunt.search import doe

NOTEBOOKS = outputs.NOTEBOOKS
QUICK_N = 150
FIGURES = list(outputs.FIGURES)
TABLES = list(outputs.TABLES)


def to_ipynb(name: str, folder: Path) -> Path:
    """The jupytext source notebooks/<name>.py as an .ipynb in ``folder``."""
    nb = jupytext.read(paths.NOTEBOOKS / f"{name}.py")
    out = folder / f"{name}.ipynb"
    nbformat.write(nb, out)
    return out


def execute(name: str, src: Path, out: Path, **parameters) -> Path:
    result = out.parent / f"{name}.executed.ipynb"
    pm.execute_notebook(str(src), str(result), parameters=parameters, cwd=str(paths.ROOT), kernel_name="python3",
                        progress_bar=False)
    return result


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    folder = tmp_path_factory.mktemp("notebooks")
    return {n: to_ipynb(n, folder) for n in NOTEBOOKS}


def test_parameter_cells_hold_exactly_the_declared_parameters(sources):
    for name, src in sources.items():
        declared = set(pm.inspect_notebook(str(src)))
        assert declared == set(parameters.PARAMETERS[name]), name


@pytest.fixture(scope="module")
def built(sources, tmp_path_factory):
    """All registered notebooks run with quick parameters into a temporary output folder."""
    pytest.importorskip("SALib")
    pytest.importorskip("pymoo")
    root = tmp_path_factory.mktemp("paper")
    out, results = root / "out", root / "results"
    search = {"quick": True, "quick_n_sets": QUICK_N, "results_dir": str(results), "progress": False}
    params = {"00_identification": {"quick": True}, "01_vehicle_model": {"quick": True}, "02_design_process": search,
              "03_matching_rules": search,
              "04_stability_analysis": {"quick": True}, "05_beyond_the_paper": {"quick": True}}
    executed = {n: execute(n, sources[n], root / n, output_dir=str(out), **params[n]) for n in NOTEBOOKS}
    return {"root": root, "out": out, "results": results, "executed": executed}


def tex_sources() -> dict[str, str]:
    """main.tex and the hand-written .tex files it \\inputs (e.g. forensics_section.tex): name -> text."""
    main = (paths.PAPER / "main.tex").read_text()
    out = {"main.tex": main}
    for name in re.findall(r"\\input\{([^}]+)\}", main):
        f = name if name.endswith(".tex") else name + ".tex"
        if not f.startswith(("tables/", "generated/")) and (paths.PAPER / f).is_file():
            out[name] = (paths.PAPER / f).read_text()
    return out


def test_main_tex_uses_exactly_the_registered_outputs():
    sources = tex_sources()
    tex = "\n".join(sources.values())
    figures = set(re.findall(r"\\includegraphics(?:\[[^\]]*\])?\{([^}]+)\}", tex))
    inputs = set(re.findall(r"\\input\{([^}]+)\}", tex)) - set(sources)
    assert figures == set(outputs.FIGURES)
    assert inputs == {f"tables/{t}.tex" for t in outputs.TABLES} | {outputs.NUMBERS}


@pytest.mark.slow
@pytest.mark.e2e
def test_every_figure_table_and_macro_file_is_written(built):
    out = built["out"]
    missing = [f"figures/{f}.{e}" for f in FIGURES for e in ("pdf", "png")
               if not (out / "figures" / f"{f}.{e}").is_file() or (out / "figures" / f"{f}.{e}").stat().st_size < 1000]
    missing += [f"tables/{t}.tex" for t in TABLES
                if not (out / "tables" / f"{t}.tex").is_file() or (out / "tables" / f"{t}.tex").stat().st_size < 100]
    assert not missing
    numbers = latex.parse_numbers(out / "generated" / "numbers.tex")
    assert len(numbers) > 100
    # every generated macro main.tex uses (camelCase names; LaTeX's own are lower case) is defined
    tex = "\n".join(tex_sources().values())
    own = set(re.findall(r"\\newcommand\{\\([A-Za-z]+)\}", tex))
    used = {m for m in re.findall(r"\\([A-Za-z]+)", tex) if re.search(r"[a-z][A-Z]", m)} - own
    assert used and not sorted(used - set(numbers))
    for name, nb in built["executed"].items():
        assert nbformat.read(nb, as_version=4).cells, name


def _cell_numbers(tex: str, start: str) -> list[list[str]]:
    """Cells of the body rows of a generated table that start with ``start``."""
    return [[c.strip() for c in line.rstrip("\\ ").split("&")] for line in tex.splitlines() if line.startswith(start)]


@pytest.mark.slow
@pytest.mark.e2e
def test_numbers_and_tables_equal_what_the_package_computes(built):
    out = built["out"]
    num = latex.parse_numbers(out / "generated" / "numbers.tex")
    # --- notebook 01: the model
    v = rh.models.load().vehicle
    assert num["nStates"] == str(statespace.system_parts(v).nstate)
    assert num["nCoordinates"] == "25"
    # --- notebook 04: Table 3 recomputed here from the published parameters
    pub = pd.read_csv(paths.PAPER_TABLE3, comment="#")
    designs = pub[list(units.DESIGN_COLUMNS)].to_numpy(float)
    ours = rh.robust_indices(designs)
    words = {"zeta_low": "ZetaLow", "zeta_norm": "ZetaNorm", "std_par": "StdPar", "std_lambda": "StdLambda"}
    digits = ["One", "Two", "Three", "Four", "Five", "Six"]
    for i in range(6):
        for idx, w in words.items():
            assert num[f"ours{w}S{digits[i]}"] == latex.fmt(ours[idx].iloc[i], 3), (i, idx)
    for idx, w in words.items():
        mae = float(np.mean(np.abs(ours[idx].to_numpy() - pub[idx].to_numpy())))
        assert num[f"mae{w}"] == latex.fmt(mae, 3)
    rows = _cell_numbers((out / "tables" / "table3.tex").read_text(), "$s_")
    assert len(rows) == 6
    for i, r in enumerate(rows):
        assert r[8::2] == [latex.fmt(ours[idx].iloc[i], 3) for idx in words], r
        assert r[7::2] == [latex.fmt(pub[idx].iloc[i], 2) for idx in words], r
    crit = rh.critical_speed(designs[0], 0.17)
    assert num["critHuntingSOne"] == latex.fmt(crit, 0)
    # --- notebooks 02/03: the search, recounted from its results file
    files = sorted(built["results"].glob("doe-*.parquet"))
    assert len(files) == 1
    df, info = doe.load_results(files[0])
    assert info["n_sets"] == QUICK_N and num["nSets"] == str(QUICK_N)
    th = pd.read_csv(paths.THRESHOLDS, comment="#").set_index("index")
    ok = np.ones(len(df), bool)
    for idx in words:
        lo = th.loc[idx, "min"] if np.isfinite(th.loc[idx, "min"]) else -np.inf
        hi = th.loc[idx, "max"] if np.isfinite(th.loc[idx, "max"]) else np.inf
        ok &= (df[idx] >= lo).to_numpy() & (df[idx] <= hi).to_numpy()
    assert num["nPassed"] == latex.fmt(int(ok.sum())) == num["nPassedThree"]
    passed = df[ok]
    counts = [((passed.zeta_low >= -0.40) & (passed.zeta_low <= -0.25)).sum(), (passed.std_par <= 0.035).sum(),
              (passed.std_lambda <= 0.055).sum()]
    assert [num["countFirst"], num["countSecond"], num["countThird"]] == [latex.fmt(int(c)) for c in counts]
    paper_counts = pd.read_csv(paths.PAPER_COUNTS, comment="#")["count"].tolist()
    assert [num["paperCountFirst"], num["paperCountSecond"], num["paperCountThird"]] == [str(c) for c in paper_counts]
    crow = _cell_numbers((out / "tables" / "repro_counts.tex").read_text(), "First")
    assert crow[0][2] == f"{latex.fmt(int(counts[0]))} of {QUICK_N}"
    # --- Table 1 as written, against robusthunt/data/paper/thresholds.csv
    t1 = (out / "tables" / "table1.tex").read_text()
    assert "[$-$0.40, 0.05]" in t1 and "[$-$0.25, $-$0.15]" in t1 and r"$\leq$ 0.045" in t1 and r"$\leq$ 0.15" in t1
    # --- the executed notebooks' verdict counts add up
    n_rules = int(num["nRulesSets"])
    assert sum(int(num[k]) for k in ("nRulesSetsReproduced", "nRulesSetsPartly", "nRulesSetsNot")) == n_rules
    # every named model's statements on the typical sets, on the same grids (the three-model table)
    for name in ("Physical", "Identified", "Handbook"):
        assert sum(int(num[f"rulesSets{name}{v}"]) for v in ("Reproduced", "Partly", "Not")) == n_rules
    assert num["rulesSetsPhysicalReproduced"] == num["nRulesSetsReproduced"]
    assert num["rulesSetsHandbookReproduced"] == num["altRulesSetsReproduced"]
    assert sum(int(num[k]) for k in ("nValuesReproduced", "nValuesPartly", "nValuesNot")) == 24


@pytest.mark.slow
@pytest.mark.e2e
def test_beyond_numbers_state_the_same_budget_and_the_seeds(built):
    """Notebook 05 in quick mode: NSGA-II and DOE on the same budget (16 x 6 designs), the
    first two seeds of each, and every Sobol' index and evaluations-to-K as a macro."""
    num = latex.parse_numbers(built["out"] / "generated" / "numbers.tex")
    assert num["mooBudget"] == "96" and num["mooSeeds"] == "1, 2" and num["doeSeeds"] == "2023, 2024"
    assert num["gsaNDesigns"] == "256" and num["gsaStdParSamples"] == "20" and num["checkFullSamples"] == r"1\,000"
    assert len([k for k in num if k.startswith("sobol")]) == 4 * 6 * 4
    for cond in ("First", "Second", "Third"):
        for m in ("Nsga", "Doe"):
            assert f"evalsToK{cond}{m}" in num and num[f"reachedK{cond}{m}"].endswith("of 2")
    assert 0 <= float(num["hvNsga"]) <= 1 and 0 <= float(num["hvDoe"]) <= 1
    for k in ("verdictGsaThird", "verdictGsaFirst", "verdictGaFinds", "verdictGaMatching"):
        assert num[k] in ("consistent", "not consistent", "inconclusive"), k
    runs = (built["out"] / "tables" / "beyond_runs.tex").read_text()
    assert runs.count("NSGA-II seed") == 2 and runs.count("DOE seed") == 2
    assert all(line.split("&")[1].strip() == "96" for line in runs.splitlines() if " seed " in line)


@pytest.mark.slow
@pytest.mark.e2e
def test_narrower_threshold_run_reuses_the_cached_search(built, sources):
    """The README example: notebook 03 with ``-p quick True -p zeta_low_max -0.30``."""
    out2 = built["root"] / "narrow"
    execute("03_matching_rules", sources["03_matching_rules"], built["root"] / "narrow_nb", output_dir=str(out2),
            quick=True, quick_n_sets=QUICK_N, results_dir=str(built["results"]), progress=False, zeta_low_max=-0.30)
    assert len(list(built["results"].glob("doe-*.parquet"))) == 1          # no new search was run
    a = latex.parse_numbers(built["out"] / "generated" / "numbers.tex")
    b = latex.parse_numbers(out2 / "generated" / "numbers.tex")
    assert int(b["nPassedThree"]) <= int(a["nPassedThree"])
    df, _ = doe.load_results(next(built["results"].glob("doe-*.parquet")))
    expect = df["passed"] & (df["zeta_low"] <= -0.30)
    assert b["nPassedThree"] == latex.fmt(int(expect.sum()))
    assert (out2 / "figures" / "fig03_design_results.png").stat().st_size > 1000


@pytest.mark.slow
@pytest.mark.e2e
def test_pdf_builds(built):
    latexmk = shutil.which("latexmk")
    if latexmk is None:
        pytest.skip("latexmk not found: PDF build NOT tested (make test installs TeX Live only as root on "
                    "Debian/Ubuntu; see `make tex`)")
    out = built["out"]
    for name in tex_sources():
        f = name if name.endswith(".tex") else name + ".tex"
        shutil.copy(paths.PAPER / f, out / f)
    shutil.copy(paths.PAPER / "references.bib", out / "references.bib")
    r = subprocess.run([latexmk, "-pdf", "-interaction=nonstopmode", "-halt-on-error", "main.tex"], cwd=out,
                       capture_output=True, text=True, timeout=240)
    assert r.returncode == 0, r.stdout[-3000:]
    pdf = out / "main.pdf"
    assert pdf.is_file() and pdf.stat().st_size > 100_000
    log = (out / "main.log").read_text(errors="replace")
    assert "Undefined control sequence" not in log
    assert not re.search(r"Reference `[^']+' on page \d+ undefined", log)
    test_manuscript.check_build(out)        # numbering, caption clashes, citations (tests/test_manuscript.py)


#: (notebook, injected parameters, message); the first runs through papermill in `make test`,
#: the others in `make test-all`; all of them go through the checker in `make test`
BAD_PARAMETERS = [
    ("03_matching_rules", {"zeta_low_min": 0.1, "results_dir": "/nonexistent/never-created"},
     "threshold range of zeta_low is upside down: min 0.1 > max 0.05"),
    ("01_vehicle_model", {"zeta_lo_max": -0.3}, "unknown parameter 'zeta_lo_max'"),
    ("03_matching_rules", {"zeta_low_max": -0.3, "zeta_low_min": -0.2}, "upside down: min -0.2 > max -0.3"),
    ("05_beyond_the_paper", {"quick": True, "popsize": 3}, "unknown parameter 'popsize' (did you mean 'pop_size'?)"),
    ("05_beyond_the_paper", {"quick": True, "gsa_n": 30}, "parameter 'gsa_n' must be a power of 2"),
]


def parameter_cells(name: str) -> tuple[str, str]:
    """(the ``parameters`` cell, the code cell after it) of notebooks/<name>.py."""
    nb = jupytext.read(paths.NOTEBOOKS / f"{name}.py")
    code = [c for c in nb.cells if c.cell_type == "code"]
    i = next(i for i, c in enumerate(code) if "parameters" in c.metadata.get("tags", []))
    return code[i].source, code[i + 1].source


@pytest.mark.parametrize("name,injected,message", BAD_PARAMETERS)
def test_bad_parameter_is_refused_by_the_checker(name, injected, message):
    """The notebook's defaults (its parameters cell, run here) with the bad parameters injected,
    through robusthunt.paper.params.check_parameters as the notebook's next cell calls it."""
    cell, _ = parameter_cells(name)
    namespace: dict = {}
    exec(compile(cell, f"{name}: parameters cell", "exec"), namespace)
    namespace.update(injected)
    with pytest.raises(parameters.ParameterError) as err:
        parameters.check_parameters(namespace, name)
    assert message in str(err.value)
    assert len(str(err.value).splitlines()) == 1


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_every_notebook_checks_its_parameters_first(name):
    """The cell after the parameters cell starts with the check, for this notebook, of every
    name the parameters cell added: nothing runs on unchecked parameters (what a papermill run
    of a bad parameter shows for one notebook below, and for five in `make test-all`)."""
    _, after = parameter_cells(name)
    first = ast.parse(after).body[0]
    assert isinstance(first, ast.Assign) and isinstance(first.value, ast.Call), after
    call = first.value
    assert ast.unparse(call.func) == "parameters.check_parameters", after
    assert [ast.unparse(a) for a in call.args] == ["globals()", repr(name)], after
    assert [(k.arg, ast.unparse(k.value)) for k in call.keywords] == [("before", "_before")], after


@pytest.mark.parametrize("name,parameters,message", [
    pytest.param(*bad, marks=() if i == 0 else (pytest.mark.slow, pytest.mark.e2e))
    for i, bad in enumerate(BAD_PARAMETERS)])
def test_bad_parameter_fails_early_with_a_clear_message(sources, tmp_path, name, parameters, message):
    with pytest.raises(pm.PapermillExecutionError) as err:
        execute(name, sources[name], tmp_path / "x", output_dir=str(tmp_path / "out"), **parameters)
    e = err.value
    assert e.ename == "ParameterError" and message in e.evalue
    assert e.exec_count <= 4          # imports, parameters, injected parameters, validation
    assert not (tmp_path / "out").exists()   # nothing was written
