"""The scorecard (robusthunt.paper.scorecard): complete, roles as declared, verdicts as checked.

The expected rows are computed from the registries (rule registry, outputs registry) and
from ``data/evidence.toml`` read here with tomllib, never from a typed list.
"""
import itertools
import math
import re
import tomllib

import numpy as np
import pandas as pd
import pytest

from robusthunt import paths
from robusthunt.analysis import table3, verdicts
from robusthunt.artefacts import readme
from robusthunt.names import INDEX_NAMES
from robusthunt.paper import outputs, rules, scorecard
from robusthunt.paper.rules import RuleCheck

FACTS = tomllib.loads(paths.EVIDENCE.read_text(encoding="utf-8"))["fact"]
ROLE = {f["key"]: f["role"] for f in FACTS}
CYCLE = (verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT)


def published_as_ours(shift: float = 0.0):
    pub = table3.load_published()
    ours = pub.set_index("set")[list(INDEX_NAMES)] + shift
    return table3.compare(ours, pub), ours


def fake_checks(group: str, verdict_of=None):
    """One RuleCheck per registered rule of ``group``, verdicts cycling (or ``verdict_of(key)``)."""
    keys = [k for k, r in rules.REGISTRY.items() if r.group == group]
    vs = [verdict_of(k) for k in keys] if verdict_of else list(itertools.islice(itertools.cycle(CYCLE), len(keys)))
    return [RuleCheck(k, rules.REGISTRY[k].where, f"statement {k}", f"evidence {k}", v) for k, v in zip(keys, vs)]


def fake_counts(verdict=verdicts.PARTLY):
    return [{"name": f"c{n}", "condition": n, "published": 10, "ours": 3, "n_sets": 1000, "scaled": 150.0,
             "ratio": 15.0, "verdict": verdict} for n in (1, 2, 3)]


@pytest.fixture(scope="module")
def card():
    frame, ours = published_as_ours()
    return scorecard.build(frame, ours, fake_checks("sets"), fake_checks("search"), fake_counts())


def test_every_rule_of_the_registry_is_a_row(card):
    assert set(rules.REGISTRY) <= set(card["item"])
    assert len(card[card["kind"].isin(["rule", "statement"])]) == len(rules.REGISTRY) + 1  # + the sets' conditions


def test_every_fact_of_the_evidence_catalogue_is_covered(card):
    covered = {k for keys in card["evidence"] for k in keys}
    assert covered == set(ROLE), sorted(set(ROLE) ^ covered)


def test_roles_match_evidence_toml(card):
    for _, r in card.iterrows():
        expected = "+".join(sorted({ROLE[k] for k in r["evidence"]})) or "none"
        assert r["role"] == expected, r["item"]
    by_item = card.set_index("item")["role"]
    for f in FACTS:
        if f["kind"] in ("rule_search", "rule_sets"):
            assert by_item[f["rule"]] == f["role"], f["key"]
    # the catalogue's comment: setsPass states what the facts passes.s1-s6 (role fit) state
    assert by_item["setsPass"] == "fit" and by_item["Table 3"] == "fit"
    assert by_item["Table 1"] == by_item["Table 2"] == "none"
    assert {by_item[f"Count, condition {n}"] for n in (1, 2, 3)} == {"holdout"}


def test_every_paper_table_and_figure_is_a_row(card):
    figs = {int(m.group(1)): f for f in outputs.FIGURES if (m := re.match(r"fig(\d+)_", f))}
    tabs = {int(m.group(1)): t for t in outputs.TABLES if (m := re.fullmatch(r"table(\d+)", t))}
    rows = card.set_index("item")
    for n in range(1, max(figs) + 1):
        r = rows.loc[f"Fig. {n}"]
        if n in figs:
            assert r["artefact"] == f"figures/{figs[n]}.pdf" and r["verdict"] != scorecard.NOT_DRAWN
        else:
            assert r["artefact"] == "" and r["verdict"] == scorecard.NOT_DRAWN
    for n in range(1, max(tabs) + 1):
        assert rows.loc[f"Table {n}", "artefact"].startswith(f"tables/{tabs[n]}.tex")


def test_verdicts_are_the_checks_verdicts(card):
    checks = {c.key: c.verdict for g in ("search", "sets") for c in fake_checks(g)}
    rows = card.set_index("item")
    for key, v in checks.items():
        assert rows.loc[key, "verdict"] == v, key
        assert rows.loc[key, "ours"] == f"evidence {key}"
    assert all(rows.loc[f"Count, condition {n}", "verdict"] == verdicts.PARTLY for n in (1, 2, 3))


def test_a_figure_combines_the_verdicts_that_cite_it():
    frame, ours = published_as_ours()
    fig4 = [k for k, r in rules.REGISTRY.items() if re.search(r"Fig\. 4\b", r.where)]
    assert fig4
    every = scorecard.build(frame, ours, fake_checks("sets"), fake_checks("search", lambda k: verdicts.REPRODUCED))
    assert every.set_index("item").loc["Fig. 4", "verdict"] == verdicts.REPRODUCED
    one_not = fake_checks("search", lambda k: verdicts.NOT if k == fig4[0] else verdicts.REPRODUCED)
    mixed = scorecard.build(frame, ours, fake_checks("sets"), one_not)
    assert mixed.set_index("item").loc["Fig. 4", "verdict"] == verdicts.PARTLY


def test_missing_evidence_is_said_so():
    frame, ours = published_as_ours()
    some = fake_checks("sets")[1:]                                   # the first rule did not apply
    card = scorecard.build(frame, ours, some, None, None).set_index("item")
    first_sets = next(k for k, r in rules.REGISTRY.items() if r.group == "sets")
    assert card.loc[first_sets, "verdict"] == scorecard.NOT_APPLICABLE
    search = [k for k, r in rules.REGISTRY.items() if r.group == "search" and k not in scorecard.STANDS_FOR]
    assert {card.loc[k, "verdict"] for k in search} == {scorecard.NOT_RECORDED}
    assert card.loc["Count, condition 1", "verdict"] == scorecard.NOT_RECORDED


def test_table3_and_the_sets_conditions():
    """Ours = published: Table 3 reproduced; ours off by 1 (>> 2 x tolerance): not reproduced."""
    frame, ours = published_as_ours()
    rows = scorecard.build(frame, ours, None).set_index("item")
    assert rows.loc["Table 3", "verdict"] == verdicts.REPRODUCED
    assert rows.loc["Table 3", "ours"] == "24 of 24 values within tolerance"
    # the published s1-s6 meet their own conditions (the paper picked them so; data/evidence.toml)
    assert rows.loc["Sets' conditions", "verdict"] == verdicts.REPRODUCED
    frame, ours = published_as_ours(shift=1.0)
    rows = scorecard.build(frame, ours, None).set_index("item")
    assert rows.loc["Table 3", "verdict"] == verdicts.NOT
    assert rows.loc["Sets' conditions", "verdict"] == verdicts.NOT


def test_combine():
    R, P, N = verdicts.REPRODUCED, verdicts.PARTLY, verdicts.NOT
    assert scorecard.combine([R, R]) == R and scorecard.combine([N, N]) == N
    assert scorecard.combine([R, N]) == P and scorecard.combine([P]) == P
    assert scorecard.combine([R, scorecard.NOT_RECORDED]) == R
    assert scorecard.combine([]) == scorecard.NOT_RECORDED


def test_latex_and_markdown_have_one_row_per_item(card, tmp_path):
    tex = scorecard.latex_tex(card)
    body = tex.split(r"\endlastfoot")[1].split(r"\end{longtable}")[0]
    assert len([line for line in body.splitlines() if line.endswith(r"\\")]) == len(card)
    assert r"\label{tab:scorecard}" in tex
    md = scorecard.markdown(card)
    assert len(md.strip().splitlines()) == len(card) + 2
    written = scorecard.write(tmp_path, card)
    assert [p.relative_to(tmp_path).as_posix() for p in written] == ["tables/scorecard.tex", "generated/scorecard.md"]
    assert "tables/scorecard.tex" in outputs.files("04_stability_analysis")


def test_search_verdicts_count_the_stored_search():
    """The counts from the shipped paper-size search, recounted here with numpy."""
    results = scorecard.stored_search(50_000, 2023)
    if results is None:
        pytest.skip("the paper-size search is neither shipped nor cached")
    checks, counts = scorecard.search_verdicts(results)
    assert {c.key for c in checks} <= {k for k, r in rules.REGISTRY.items() if r.group == "search"}
    cond = pd.read_csv(paths.CONDITIONS, comment="#")
    paper = pd.read_csv(paths.PAPER_COUNTS, comment="#").set_index("condition")["count"]
    passed = results["passed"].astype(bool).to_numpy()
    for row, (_, c) in zip(counts, cond.iterrows()):
        x = results[c["index"]].to_numpy(float)
        lo = -np.inf if pd.isna(c["min"]) else c["min"]
        hi = np.inf if pd.isna(c["max"]) else c["max"]
        ours = int((passed & (x >= lo) & (x <= hi)).sum())
        assert row["ours"] == ours and row["n_sets"] == 50_000 and row["published"] == paper[c["condition"]]
        assert math.isclose(row["ratio"], ours / paper[c["condition"]])


def test_a_stand_in_rule_without_a_verdict_is_no_row():
    """A rule that stands for others (a condition without designs) is a row only with a verdict."""
    frame, ours = published_as_ours()
    key, stands_for = next(iter(scorecard.STANDS_FOR.items()))
    assert set(stands_for) <= set(rules.REGISTRY) and rules.REGISTRY[key].group == "search"
    without = [c for c in fake_checks("search") if c.key != key]
    card = scorecard.build(frame, ours, fake_checks("sets"), without).set_index("item")
    assert key not in card.index and set(stands_for) <= set(card.index)
    assert scorecard.NOT_APPLICABLE not in set(card["verdict"])
    with_it = scorecard.build(frame, ours, fake_checks("sets"), fake_checks("search")).set_index("item")
    assert key in with_it.index


def test_appendix_table_1_is_a_row_with_what_the_model_changes():
    import robusthunt as rh
    frame, ours = published_as_ours()
    setup = rh.load()
    row = scorecard.build(frame, ours, None, setup=setup).set_index("item").loc[scorecard.APPENDIX_TABLE[0]]
    v = setup.vehicle
    changed = v.I_c_roll != v.I_cx or v.I_c_yaw != v.I_cz or v.creep_factor != 1
    assert row["verdict"] == (scorecard.INPUT_CHANGED if changed else scorecard.INPUT)
    assert row["artefact"] == "tables/appendix_vehicle.tex, tables/assumptions_model.tex"
    as_printed = setup.replace(vehicle=v.replace(carbody_roll_inertia=None, carbody_yaw_inertia=None,
                                                 carbody_inertias_exchanged=0,
                                                 creep_factor=1.0))
    row = scorecard.build(frame, ours, None, setup=as_printed).set_index("item").loc[scorecard.APPENDIX_TABLE[0]]
    assert row["verdict"] == scorecard.INPUT and row["ours"] == "every value used as printed"


def test_ours_names_our_table_or_figure(card, tmp_path):
    """LaTeX: a hyperlinked \\ref per artefact; Markdown: tokens that the build's numbers resolve."""
    (tmp_path / "tables").mkdir()
    (tmp_path / "tables" / "table3.tex").write_text("\\caption{x}\\label{tab:sets}\n")
    tex = scorecard.latex_tex(card, tmp_path)
    row = next(line for line in tex.splitlines() if line.startswith("Table 3"))
    assert "Table~\\ref{tab:sets}" in row and "tables/repro" in row.replace("\\_", "_")  # no label: the file
    assert "Fig.~\\ref{fig:third3d}" in tex                                       # from main.tex's figures
    md = scorecard.markdown(card, tmp_path, tokens=True)
    assert "[[ref:tab:sets]]" in md
    shown = scorecard.markdown(card, tmp_path, numbers={})                      # no build: the label
    assert "| Table 3 | Table [tab:sets], tables/repro_table3.tex |" in shown
    # before any build, the paper's own numbers are known (ours keep them)
    assert scorecard.ref_numbers(tmp_path, aux=tmp_path / "none.aux")["tab:sets"] == "3"
    resolved = readme.resolve(md, {"tab:sets": "3", "fig:third3d": "10"})
    assert "| Table 3 | Table 3, tables/repro_table3.tex |" in resolved and "| Fig. 10 | Fig. 10 |" in resolved
    aux = tmp_path / "main.aux"
    aux.write_text("\\newlabel{tab:sets}{{3}{12}{x}{table.3}{}}\n\\newlabel{sec:forensics}{{B.4}{20}{}{}{}}\n")
    assert readme.aux_numbers(aux) == {"tab:sets": "3", "sec:forensics": "B.4"}
    assert readme.ref_text("sec:forensics", readme.aux_numbers(aux)) == "§B.4"
    assert readme.ref_text("tab:nothing", {}) == "Table [tab:nothing]"


def test_the_readme_gets_the_numbers_of_the_build(tmp_path):
    """robusthunt.artefacts.readme.update resolves the scorecard's references from the .aux."""
    path = tmp_path / "README.md"
    path.write_text("x\n<!-- timings:start -->\n<!-- timings:end -->\n<!-- scorecard:start -->\nold\n"
                    "<!-- scorecard:end -->\n")
    md = tmp_path / "scorecard.md"
    md.write_text("| Table 3 | [[ref:tab:sets]], [[ref:tab:repro-table3]] |\n")
    aux = tmp_path / "main.aux"
    aux.write_text("\\newlabel{tab:sets}{{3}{12}{}{table.3}{}}\n\\newlabel{tab:repro-table3}{{B.2}{30}{}{table.B.2}{}}\n")
    readme.update(path, md, aux)
    assert readme.block(path.read_text(), "scorecard") == "| Table 3 | Table 3, Table B.2 |"
