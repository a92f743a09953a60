"""The design explorer of the documentation site: a parallel-coordinates view of the designs.

``make docs`` (``docs/conf.py``) calls :func:`write`, which takes the shipped paper-size search
of the default model (``data/shipped/doe-<key>.parquet`` of :func:`robusthunt.artefacts.shipped.paper_key`,
sha256-verified), builds a plotly ``parcoords`` figure of the six design parameters (Table 2)
and the four robust indices (Table 1), and writes an HTML fragment for ``docs/explorer.md``
plus plotly's JavaScript bundle (from the plotly package, no CDN).

Which designs.  Every design that passes Table 1 (``passed``), none drawn at random, so the
presets count exactly what the manuscript counts.  Not also those that failed at the last stage
(std(ζ_par)): they would be the only others with all four indices (a design that fails an
earlier stage never gets the later ones), but they add half as many lines again, and a
parallel-coordinates plot drawn in software WebGL (a browser without a GPU) already takes
tens of seconds for the passing ones; ``tests/test_docs_browser.py`` reports the times.  The
page states how many designs it shows (``docs/explorer.md``).  Values are drawn as computed
(never rounded: a design at a threshold must stay on its side of it).

Axes.  Each axis spans a rounded range around its values (:func:`axis_range`: two
significant digits of its span), so its end labels read ``100`` or ``-0.15``, never a raw
extreme; an unbounded side of a Table 1 range is drawn at that rounded end.

Presets.  One for Table 1 (``robusthunt/data/paper/thresholds.csv``) and one per Section 3.2
single-index condition (``robusthunt/data/paper/single_index_conditions.csv``), which narrows its own
index on top of Table 1's ranges, as the paper applies it to the designs that passed Table 1.
Each preset is listed with our count and the paper's (``robusthunt/data/paper/counts.csv``).  A few
lines of JavaScript count the designs inside every constraint range and show "N of M designs
remain" after every brush (plotly's ``plotly_restyle`` event) or preset.
"""
from __future__ import annotations

import html
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import models
from ..analysis.designspace import PAPER_N_SETS
from ..analysis.models import Setup
from ..analysis.thresholds import load_conditions
from ..names import INDEX_NAMES, PARAMETER_NAMES, PARAMETER_UNIT
from ..search import discrete
from . import shipped

#: axis label of each robust index (plain text: plotly's axis labels are not LaTeX)
INDEX_LABELS: dict[str, str] = {"zeta_low": "ζ_low", "zeta_norm": "ζ_norm",
                                "std_par": "std(ζ_par)", "std_lambda": "std(ζ_λ)"}
#: the columns shown, in axis order: the six parameters, then the indices in Table 1's order
COLUMNS: tuple[str, ...] = PARAMETER_NAMES + INDEX_NAMES
PLOT_ID = "explorer-plot"
COUNT_ID = "explorer-count"
PLOTLY_JS = "plotly.min.js"
TABLE1 = "Table 1"
NO_CONSTRAINT = "No constraint"


def shipped_search(directory: str | Path | None = None, *, setup: Setup | None = None) -> tuple[pd.DataFrame, dict]:
    """The shipped paper-size search of a model: (results table, its manifest entry).

    Parameters
    ----------
    directory : str or Path, optional
        Folder of the shipped results (default ``data/shipped/``).
    setup : robusthunt.models.Setup | None, default None
        The model (default the default model): its paper-size search's key
        (:func:`robusthunt.artefacts.shipped.paper_key`) names the file.

    Returns
    -------
    results : pandas.DataFrame
        One row per evaluated design: the six parameters (the paper's units, kN/mm and
        kN s/m), the four indices (NaN where the sequential filter skipped one), ``passed``.
    entry : dict
        The manifest entry of the file (``file``, ``config_key``, ``n_sets``, ``seed``, ...).

    Raises
    ------
    robusthunt.artefacts.shipped.ShippedError
        When the search of the current configuration is not shipped (or its sha256 does not verify).
    """
    directory = Path(directory if directory is not None else shipped.SHIPPED)
    key = shipped.paper_key(setup)
    path = shipped.lookup(key, directory)  # verifies the sha256
    if path is None:
        raise shipped.ShippedError(f"{directory / shipped.MANIFEST_NAME}: no shipped design search of the current "
                                   f"configuration (key {key}); run `make search`, then ship it")
    entry = next(e for e in shipped.read_manifest(directory) if e["config_key"] == key)
    return pd.read_parquet(path), entry


def designs(results: pd.DataFrame) -> pd.DataFrame:
    """The designs shown: every design that passed Table 1 (its four indices all computed).

    Parameters
    ----------
    results : pandas.DataFrame
        A design search's results (:func:`shipped_search`).

    Returns
    -------
    pandas.DataFrame
        The :data:`COLUMNS` of those designs, in the order of the search, values as computed.
    """
    missing = [c for c in (*COLUMNS, "passed") if c not in results.columns]
    if missing:
        raise ValueError(f"design search results: missing columns {missing}")
    shown = results.loc[results["passed"].astype(bool), list(COLUMNS)]
    return pd.DataFrame({c: shown[c].to_numpy(dtype=float) for c in COLUMNS})


def axis_range(values: np.ndarray) -> tuple[float, float, int]:
    """A rounded range around ``values``: its ends multiples of a step of two significant digits of the span.

    Parameters
    ----------
    values : numpy.ndarray
        The values of one axis (finite).

    Returns
    -------
    (float, float, int)
        Lower end <= every value, upper end >= every value, and the decimals the ends need
        (0 for a step of 1 or more); the ends are rounded to those decimals.
    """
    lo, hi = float(np.min(values)), float(np.max(values))
    span = hi - lo if hi > lo else max(abs(hi), 1.0)
    exponent = math.floor(math.log10(span)) - 1
    step = 10.0 ** exponent
    decimals = max(0, -exponent)
    a = round(math.floor(round(lo / step, 6)) * step, decimals)
    b = round(math.ceil(round(hi / step, 6)) * step, decimals)
    a = a if a <= lo else round(a - step, decimals)  # never inside the data after rounding
    b = b if b >= hi else round(b + step, decimals)
    return a, b, decimals


def _span(values: np.ndarray, lo: float, hi: float) -> list[float]:
    """A constraint range with the infinite sides replaced by the axis's rounded ends."""
    a, b, _ = axis_range(values)
    return [a if math.isinf(lo) else lo, b if math.isinf(hi) else hi]


def presets(shown: pd.DataFrame, *, setup: Setup | None = None) -> dict[str, dict[str, list[float]]]:
    """Constraint ranges by preset name: Table 1, then each Section 3.2 condition.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs shown (for the axis ends that replace an unbounded side).
    setup : robusthunt.models.Setup | None, default None
        The model whose Table 1 (``setup.thresholds``) gives the ranges; ``None`` for the default model.

    Returns
    -------
    dict
        ``{label: {column: [min, max]}}``; a column without an entry has no constraint.
        ``"Table 1"`` holds the thresholds of ``setup.thresholds``; each condition of
        ``robusthunt/data/paper/single_index_conditions.csv`` (label: its name) holds Table 1's
        ranges with its own index's range narrowed to the condition's.
    """
    table1 = {name: _span(shown[name].to_numpy(), c.min, c.max) for name, c in models.resolve(setup).thresholds.items()}
    out = {TABLE1: table1}
    for cond in load_conditions():
        ranges = dict(table1)
        lo, hi = table1[cond.index]
        clo, chi = _span(shown[cond.index].to_numpy(), cond.min, cond.max)
        ranges[cond.index] = [max(lo, clo), min(hi, chi)]
        out[cond.name] = ranges
    return out


def _bound(v: float) -> str:
    return "…" if math.isinf(v) else f"{v:g}"


def preset_rows(shown: pd.DataFrame, n_sets: int, *, setup: Setup | None = None) -> list[dict]:
    """What the page lists for each preset: its range, our count and the paper's.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs (:func:`designs`).
    n_sets : int
        Designs drawn by the search (our counts are out of these).
    setup : robusthunt.models.Setup | None, default None
        The model whose Table 1 gives the ranges (:func:`presets`).

    Returns
    -------
    list of dict
        ``name``, ``what`` (the range in words), ``ours`` (:func:`count`), ``paper`` (the
        published count of ``robusthunt/data/paper/counts.csv``, ``None`` for Table 1, which
        the paper does not count), ``n_sets``.
    """
    ps = presets(shown, setup=setup)
    paper = dict(zip(discrete.load_paper_counts()["condition"], discrete.load_paper_counts()["paper_count"]))
    rows = [{"name": TABLE1, "what": "the four ranges of Table 1", "ours": count(shown, ps[TABLE1]),
             "paper": None, "n_sets": n_sets}]
    for cond in load_conditions():
        rows.append({"name": cond.name,
                     "what": f"Table 1 and {INDEX_LABELS[cond.index]} in [{_bound(cond.min)}, {_bound(cond.max)}]",
                     "ours": count(shown, ps[cond.name]), "paper": int(paper[cond.number]) if cond.number in paper
                     else None, "n_sets": n_sets})
    return rows


def count(shown: pd.DataFrame, ranges: dict[str, list[float]]) -> int:
    """Number of designs inside every range (closed intervals), as the page counts them.

    Parameters
    ----------
    shown : pd.DataFrame
        The designs (:func:`designs`).
    ranges : dict[str, list[float]]
        ``{column: [min, max]}``.

    Returns
    -------
    int
        The number of designs.
    """
    ok = np.ones(len(shown), dtype=bool)
    for col, (lo, hi) in ranges.items():
        ok &= (shown[col].to_numpy() >= lo) & (shown[col].to_numpy() <= hi)
    return int(ok.sum())


def figure(shown: pd.DataFrame, ranges: dict[str, list[float]]):
    """The plotly parallel-coordinates figure, ``ranges`` as the initial constraint ranges.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs (:func:`designs`).
    ranges : dict
        ``{column: [min, max]}``, the initial brushed ranges (:func:`presets`).

    Returns
    -------
    plotly.graph_objects.Figure
        Lines coloured by ζ_norm; each axis over its :func:`axis_range`, its labels with
        the decimals of that range.
    """
    import plotly.graph_objects as go

    dims = []
    for c in COLUMNS:
        v = shown[c].to_numpy()
        lo, hi, decimals = axis_range(v)
        label = f"{c} [{PARAMETER_UNIT[c]}]" if c in PARAMETER_UNIT else INDEX_LABELS[c]
        d = dict(label=label, values=[float(x) for x in v], range=[lo, hi], tickformat=f".{decimals}~f")
        if c in ranges:
            d["constraintrange"] = [float(x) for x in ranges[c]]
        dims.append(d)
    line = dict(color=[float(x) for x in shown["zeta_norm"]], colorscale="Viridis", showscale=True,
                colorbar=dict(title=dict(text="ζ_norm")))
    fig = go.Figure(go.Parcoords(dimensions=dims, line=line, unselected=dict(line=dict(opacity=0.03))))
    fig.update_layout(margin=dict(l=60, r=60, t=60, b=30), height=520, font=dict(size=12))
    return fig


_SCRIPT = """
(function () {
  var spec = %(spec)s;
  var gd = document.getElementById(spec.plot_id);
  var out = document.getElementById(spec.count_id);
  function inside(v, cr) {
    if (cr === undefined || cr === null) return true;
    var rs = Array.isArray(cr[0]) ? cr : [cr];
    for (var k = 0; k < rs.length; k++) if (v >= rs[k][0] && v <= rs[k][1]) return true;
    return false;
  }
  function update() {
    var dims = gd.data[0].dimensions, n = dims[0].values.length, left = 0;
    for (var r = 0; r < n; r++) {
      var ok = true;
      for (var d = 0; d < dims.length && ok; d++) ok = inside(dims[d].values[r], dims[d].constraintrange);
      if (ok) left++;
    }
    out.textContent = left.toLocaleString("en-US") + " of " + n.toLocaleString("en-US") + " designs remain";
    out.dataset.remaining = left;
    out.dataset.updates = Number(out.dataset.updates || 0) + 1;
  }
  function apply(name) {
    var ranges = spec.presets[name] || {}, upd = {};  // "No constraint": none
    spec.columns.forEach(function (c, i) { upd["dimensions[" + i + "].constraintrange"] = [ranges[c] || null]; });
    Plotly.restyle(gd, upd);
  }
  function start() {  // after the page is laid out: the plot takes its column's width
    Plotly.newPlot(gd, spec.figure.data, spec.figure.layout, {responsive: true, displaylogo: false})
      .then(function () { update(); gd.on("plotly_restyle", update); });
    document.querySelectorAll("button[data-preset]").forEach(function (b) {
      b.addEventListener("click", function () { apply(b.getAttribute("data-preset")); });
    });
  }
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start); else start();
})();
"""


def _preset_table(rows: list[dict], n_shown: int) -> str:
    """The presets as an HTML table: button, range, our count, the paper's."""
    def cell(row):
        return ("not given" if row["paper"] is None else f"{row['paper']:,}")
    body = "\n".join(
        f'<tr><td><button type="button" class="btn btn-sm btn-outline-primary" data-preset="{html.escape(r["name"])}">'
        f'{html.escape(r["name"])}</button></td><td>{html.escape(r["what"])}</td>'
        f'<td class="text-end" data-ours="{r["ours"]}">{r["ours"]:,}</td>'
        f'<td class="text-end">{cell(r)}</td></tr>' for r in rows)
    n_sets = rows[0]["n_sets"]
    return ('<table class="table rh-explorer-presets">\n'
            f'<thead><tr><th>preset</th><th>ranges</th><th class="text-end">ours (of {n_sets:,} drawn)</th>'
            f'<th class="text-end">paper (of {PAPER_N_SETS:,} drawn)</th></tr></thead>\n'
            f"<tbody>\n{body}\n"
            f'<tr><td><button type="button" class="btn btn-sm btn-outline-primary" data-preset="{NO_CONSTRAINT}">'
            f'{NO_CONSTRAINT}</button></td><td>no range</td><td class="text-end">{n_shown:,}</td><td></td></tr>\n'
            "</tbody></table>")


def page_html(shown: pd.DataFrame, n_sets: int, static_prefix: str = "_static/", *, setup: Setup | None = None) -> str:
    """The HTML fragment of the explorer page: preset table, count, plot div and scripts.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs (:func:`designs`).
    n_sets : int
        Designs drawn by the search (:func:`preset_rows`).
    static_prefix : str
        Where the page finds :data:`PLOTLY_JS`, relative to the page.
    setup : robusthunt.models.Setup | None, default None
        The model whose Table 1 gives the first preset (:func:`presets`); ``None`` for the default model.

    Returns
    -------
    str
        HTML for a ``raw`` block of ``docs/explorer.md``.
    """
    ps = presets(shown, setup=setup)
    fig = figure(shown, ps[TABLE1])
    spec = {"plot_id": PLOT_ID, "count_id": COUNT_ID, "columns": list(COLUMNS), "presets": ps,
            "figure": fig.to_plotly_json()}
    n0 = count(shown, ps[TABLE1])
    return (f"{_preset_table(preset_rows(shown, n_sets, setup=setup), len(shown))}\n"
            f'<p><strong id="{COUNT_ID}" data-remaining="{n0}">{n0:,} of {len(shown):,} designs remain</strong></p>\n'
            f'<div id="{PLOT_ID}" style="width:100%;min-height:520px"></div>\n'
            f'<script src="{static_prefix}{PLOTLY_JS}"></script>\n'
            f"<script>{_SCRIPT % {'spec': json.dumps(spec, separators=(',', ':'))}}</script>\n")


def write(html_path: str | Path, static_dir: str | Path, *, setup: Setup | None = None) -> dict:
    """Write the explorer's HTML fragment and plotly's JavaScript bundle (for ``make docs``).

    Files are rewritten only when their content changes (Sphinx then rebuilds nothing).

    Parameters
    ----------
    html_path : str or Path
        The HTML fragment (included by ``docs/explorer.md``).
    static_dir : str or Path
        Folder for :data:`PLOTLY_JS` (a Sphinx ``html_static_path`` entry).
    setup : robusthunt.models.Setup | None, default None
        The model (:func:`shipped_search`, :func:`presets`); ``None`` for the default model.

    Returns
    -------
    dict
        What the page states: ``shown`` (designs that pass Table 1), ``n_sets``
        and ``config_key`` of the shipped search, ``table1`` (designs inside the Table 1 ranges).
    """
    from plotly.offline import get_plotlyjs

    setup = models.resolve(setup)
    results, entry = shipped_search(setup=setup)
    shown = designs(results)
    n_sets = int(entry.get("n_sets", len(results)))
    _write_if_changed(Path(html_path), page_html(shown, n_sets, setup=setup))
    _write_if_changed(Path(static_dir) / PLOTLY_JS, get_plotlyjs())
    return {"shown": len(shown), "n_sets": n_sets, "config_key": entry["config_key"],
            "table1": count(shown, presets(shown, setup=setup)[TABLE1])}


def _write_if_changed(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")
