"""Notebook 05 (beyond the paper) end to end in quick mode through papermill, and its macros
against what the package computes."""
import jupytext
import nbformat
import papermill as pm
import pytest

pytest.importorskip("SALib")
pytest.importorskip("pymoo")

from robusthunt import paths, report  # noqa: E402

NAME = "05_beyond_the_paper"
FIGURES = ["fig_beyond_sobol", "fig_beyond_evaluations_to_k", "fig_beyond_hypervolume", "fig_beyond_pareto",
           "fig_beyond_interval_shares", "fig_beyond_std_par_check_20"]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("beyond")
    src = root / f"{NAME}.ipynb"
    nbformat.write(jupytext.read(paths.NOTEBOOKS / f"{NAME}.py"), src)
    out = root / "out"
    pm.execute_notebook(str(src), str(root / f"{NAME}.executed.ipynb"), parameters={"quick": True, "output_dir": str(out)},
                        cwd=str(paths.ROOT), kernel_name="python3", progress_bar=False)
    return out


@pytest.mark.e2e
def test_quick_run_writes_figures_table_and_macros(built):
    for f in FIGURES:
        for ext in ("pdf", "png"):
            p = built / "figures" / f"{f}.{ext}"
            assert p.is_file() and p.stat().st_size > 1000, p
    assert (built / "tables" / "beyond_evals_to_k.tex").stat().st_size > 100
    num = report.parse_numbers(built / "generated" / "numbers.tex")
    assert num["mooBudget"] == "96" and num["mooSeeds"] == "1, 2" and num["doeSeeds"] == "2023, 2024"
    assert num["gsaNDesigns"] == "256" and num["gsaStdParSamples"] == "20" and num["checkFullSamples"] == r"1\,000"
    assert len([k for k in num if k.startswith("sobol")]) == 4 * 6 * 4
    for cond in ("First", "Second", "Third"):
        for m in ("Nsga", "Doe"):
            assert f"evalsToK{cond}{m}" in num and num[f"reachedK{cond}{m}"].endswith("of 2")
    assert 0 <= float(num["hvNsga"]) <= 1 and 0 <= float(num["hvDoe"]) <= 1


@pytest.mark.e2e
def test_unknown_parameter_fails_early(tmp_path):
    src = tmp_path / f"{NAME}.ipynb"
    nbformat.write(jupytext.read(paths.NOTEBOOKS / f"{NAME}.py"), src)
    with pytest.raises(pm.PapermillExecutionError) as err:
        pm.execute_notebook(str(src), str(tmp_path / "x.ipynb"), parameters={"quick": True, "popsize": 3,
                            "output_dir": str(tmp_path / "out")}, cwd=str(paths.ROOT), kernel_name="python3",
                            progress_bar=False)
    assert err.value.ename == "ParameterError" and "popsize" in err.value.evalue
    assert not (tmp_path / "out").exists()
