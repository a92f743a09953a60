"""The notebooks' display helpers (robusthunt.paper.display): readable text, complete tables,
numbers formatted by what they are, summaries made of statements, prose from the model's files."""
from __future__ import annotations

import re
import tomllib

import numpy as np
import pandas as pd
import pytest

from robusthunt import paths
from robusthunt.analysis import models
from robusthunt.paper import display as show
from robusthunt.paper.rules.registry import RuleCheck


@pytest.mark.parametrize("tex, plain, html", [
    (r"$\zeta_{low}$ $-$0.288", "ζ_low −0.288", "ζ<sub>low</sub> −0.288"),
    (r"$\mathrm{std}(\zeta_\lambda)$", "std(ζ_λ)", "std(ζ<sub>λ</sub>)"),
    (r"$\rho$($k_{ncsx}$, $k_{px}$) = $-$0.15", "ρ(k_ncsx, k_px) = −0.15",
     "ρ(k<sub>ncsx</sub>, k<sub>px</sub>) = −0.15"),
    (r"$S_T$ 0.66 $\pm$ 0.10; 5\,\% s1--s6", "S_T 0.66 ± 0.10; 5\u2009% s1–s6",
     "S<sub>T</sub> 0.66 ± 0.10; 5\u2009% s1–s6"),
    (r"$\geq$ 20 $\to$ a < b", "≥ 20 → a < b", "≥ 20 → a &lt; b"),
    (r"below 2\,Hz, $\left$", "below 2\u2009Hz, left", "below 2\u2009Hz, left"),
])
def test_tex_text_renders_math_without_dollars(tex, plain, html):
    assert show.tex_text(tex) == plain
    assert show.tex_text(tex, html=True) == html


def test_index_and_parameter_names_become_symbols():
    assert show.symbol("zeta_low") == "ζ<sub>low</sub>"
    assert show.symbol("std_lambda", html=False) == "std(ζ_λ)"
    assert show.symbol("kncsx", html=False) == "k_ncsx"
    assert show.symbol("First Condition") == "First Condition"


def test_table_shows_every_row_and_every_character():
    long = "a statement longer than pandas' fifty-character column limit, to the very end"
    frame = pd.DataFrame({"text": [long] * 80, "n": range(80)})
    t = show.Table(frame, "caption")
    assert long in repr(t) and long in t._repr_html_()
    assert repr(t).count("\n") == 81                      # caption, header, 80 rows
    assert t._repr_html_().count("<tr") == 81 and "..." not in t._repr_html_() + repr(t)
    assert ">caption</caption>" in t._repr_html_()


def test_table_formats_numbers_by_what_they_are():
    frame = pd.DataFrame({"zeta_low": [-0.28766, 0.1], "count": [3.0, 12000.0], "pass share": [0.99828, 0.5],
                          "freq_hz": [1.9712, 4.0], "flag": [True, False], "x": [np.nan, np.inf]})
    cells = show.Table(frame).text_frame()
    assert list(cells.iloc[0]) == ["−0.288", "3", "1.00", "1.97", "yes", "–"]
    assert list(cells.iloc[1]) == ["0.100", "12,000", "0.50", "4.00", "no", "∞"]
    assert list(cells.columns) == ["ζ_low", "count", "pass share", "freq_hz", "flag", "x"]
    assert show.Table(frame, digits={"zeta_low": 1}).text_frame().iloc[0, 0] == "−0.3"


def test_plain_keeps_the_zeros_of_an_integer_part():
    assert show.plain(136189.97) == "136,190" and show.plain(0.25) == "0.25" and show.plain(1.5e-5) == "1.5e-05"


def test_small_values_keep_three_significant_digits():
    assert [show.cell_text(v) for v in (0.006336, 7.24e-219, 0.0463)] == ["0.00634", "7.24e−219", "0.0463"]


def test_table_keeps_multiindex_rows():
    frame = pd.DataFrame({"median": [1003.0, 2922.0]},
                         index=pd.MultiIndex.from_tuples([("First Condition", "NSGA-II"), ("First Condition", "DOE")]))
    text = repr(show.Table(frame, index=True))
    assert "NSGA-II" in text and "(" not in text and "1,003" in text


def test_table_keeps_multiindex_columns_and_row_labels():
    frame = pd.DataFrame([[0.25, -0.247]], index=pd.Index(["s1"], name="set"),
                         columns=pd.MultiIndex.from_tuples([("zeta_low", "paper (-)"), ("zeta_low", "ours (-)")]))
    html = show.Table(frame, index=True)._repr_html_()
    assert "ζ<sub>low</sub>" in html and "s1" in html and "−0.247" in html and "$" not in html


CHECKS = [RuleCheck("kncsxFewer", "3.1, Fig. 4", r"Most designs have $k_{ncsx}$ in Min.", r"$\rho$ = $-$0.15",
                    "partly"),
          RuleCheck("csyMore", "3.1, Fig. 5", r"The larger $c_{sy}$, the more.", "counts 1, 2", "reproduced")]


def test_checks_table_and_summary_show_statements_not_keys():
    table = show.checks_table(CHECKS)
    html, text = table._repr_html_(), repr(table)
    assert "kncsxFewer" not in html + text and "$" not in html + text
    assert "Most designs have k<sub>ncsx</sub> in Min." in html
    summary = show.summary_markdown({"Rules": show.statement_verdicts(CHECKS)}).data
    assert "kncsxFewer" not in summary and "csyMore" not in summary
    assert "1 reproduced, 1 partly" in summary
    assert "*partly*: Most designs have k<sub>ncsx</sub> in Min. (3.1, Fig. 4)" in summary
    assert "The larger" not in summary                     # a reproduced statement is only counted


def test_parameters_are_listed_once_only_where_data_filled_them():
    md = show.parameters_markdown({"quick": False, "seed": 2023, "n_sets": None},
                                  {"quick": False, "seed": None, "n_sets": None}).data
    assert "`seed` = 2023" in md and "quick" not in md and "n_sets" not in md
    assert "seed" not in show.parameters_markdown({"seed": 7}, {"seed": 7}).data


def test_models_markdown_states_each_models_rule_from_its_file():
    setups = {n: models.load(n) for n in ("physical", "handbook")}
    text = show.models_markdown(setups).data
    for name in setups:
        rule = tomllib.loads(paths.MODELS[name][1].read_text())["rule"]
        line = next(x for x in text.splitlines() if x.startswith(f"* **{name}**"))
        share = re.search(r"share of at least (\d+(?:\.\d+)?)", line).group(1)
        assert float(share) == rule["min_wheelset_share"]
        frame = re.search(r"frames carry at most (\d+(?:\.\d+)?)", line)
        assert (float(frame.group(1)) if frame else 1.0) == rule.get("max_frame_share", 1.0)


def test_vehicle_markdown_counts_what_the_table_shows():
    table = pd.DataFrame({"symbol": ["m_w", "I_cx"], "definition": ["Mass", "Roll inertia"], "unit": ["kg", "kg m2"],
                          "paper": ["1,639", "1,670,000"], "ours": ["1,639", "146,414"],
                          "status": [show.SAME, "identified"]})
    text = show.vehicle_markdown(table).data
    assert text.startswith("The model uses 1 of the 2 values as printed")
    assert "I_cx (roll inertia: 1,670,000 → 146,414 kg m2, identified)" in text and "m_w" not in text
