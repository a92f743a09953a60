"""The design explorer of the documentation site: a parallel-coordinates view of the designs.

``make docs`` (``docs/conf.py``) calls :func:`write`, which draws a random subsample of the
designs of the shipped paper-size search (``data/shipped/doe-*.parquet``, read through
:mod:`robusthunt.artefacts.shipped`), builds a plotly ``parcoords`` figure of the six design parameters
(Table 2) and the four robust indices (Table 1), and writes an HTML fragment for
``docs/explorer.md`` plus plotly's JavaScript bundle (from the plotly package, no CDN).

The initial constraint ranges are the Table 1 thresholds (``robusthunt/data/paper/thresholds.csv``); one preset
per Section 3.2 single-index condition (``robusthunt/data/paper/single_index_conditions.csv``) adds that
condition's narrower range to Table 1's.  A few lines of JavaScript count the designs inside
every constraint range and show "N of M designs remain", after every brush (plotly's
``plotly_restyle`` event) or preset.  Only designs for which the search computed all four
indices are shown (the sequential filter of Fig. 2 skips the later indices of a design that
fails an earlier one, so the others have no values to draw).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..analysis import models
from ..analysis.models import Setup
from ..analysis.thresholds import load_conditions
from ..names import INDEX_NAMES, PARAMETER_NAMES, PARAMETER_UNIT
from . import shipped

#: axis label of each robust index (plain text: plotly's axis labels are not LaTeX)
INDEX_LABELS: dict[str, str] = {"zeta_low": "ζ_low", "zeta_norm": "ζ_norm",
                                "std_par": "std(ζ_par)", "std_lambda": "std(ζ_λ)"}
#: the columns shown, in axis order: the six parameters, then the indices in Table 1's order
COLUMNS: tuple[str, ...] = PARAMETER_NAMES + INDEX_NAMES
PLOT_ID = "explorer-plot"
COUNT_ID = "explorer-count"
PLOTLY_JS = "plotly.min.js"


def shipped_search(directory: str | Path | None = None) -> tuple[pd.DataFrame, dict]:
    """The shipped paper-size search: (results table, its manifest entry).

    Parameters
    ----------
    directory : str or Path, optional
        Folder of the shipped results (default ``data/shipped/``).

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
        When no verified ``doe-*.parquet`` file is shipped (or its sha256 does not verify).
    """
    directory = Path(directory if directory is not None else shipped.SHIPPED)
    entries = [e for e in shipped.read_manifest(directory) if str(e["file"]).startswith("doe-")]
    if not entries:
        raise shipped.ShippedError(f"{directory / shipped.MANIFEST_NAME}: no shipped design search (doe-*.parquet)")
    entry = max(entries, key=lambda e: (int(e.get("n_sets", 0)), str(e.get("date", ""))))
    path = shipped.lookup(entry["config_key"], directory)  # verifies the sha256
    return pd.read_parquet(path), entry


def designs(results: pd.DataFrame, n: int, seed: int) -> tuple[pd.DataFrame, int]:
    """The designs shown: ``n`` drawn at random from those with all four indices computed.

    Parameters
    ----------
    results : pandas.DataFrame
        A design search's results (:func:`shipped_search`).
    n : int
        Number of designs to show (all of them when fewer are fully evaluated).
    seed : int
        Seed of the random subsample (``numpy.random.default_rng``).

    Returns
    -------
    shown : pandas.DataFrame
        The :data:`COLUMNS` of the drawn designs, in the order of the search, values as
        computed (not rounded: a design at a threshold must stay on its side of it).
    n_full : int
        Number of designs of the search with all four indices computed.
    """
    missing = [c for c in COLUMNS if c not in results.columns]
    if missing:
        raise ValueError(f"design search results: missing columns {missing}")
    full = results.loc[results[list(INDEX_NAMES)].notna().all(axis=1), list(COLUMNS)]
    if n < len(full):
        rows = np.sort(np.random.default_rng(seed).choice(len(full), size=n, replace=False))
        full_shown = full.iloc[rows]
    else:
        full_shown = full
    shown = pd.DataFrame({c: full_shown[c].to_numpy(dtype=float) for c in COLUMNS})
    return shown, len(full)


def _span(values: np.ndarray, lo: float, hi: float) -> list[float]:
    """A constraint range with the infinite sides replaced by the data's extremes."""
    lo = float(np.min(values)) if math.isinf(lo) else lo
    hi = float(np.max(values)) if math.isinf(hi) else hi
    return [lo, hi]


def presets(shown: pd.DataFrame, *, setup: Setup | None = None) -> dict[str, dict[str, list[float]]]:
    """Constraint ranges by preset name: Table 1, then each Section 3.2 condition.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs shown (for the extremes that replace an unbounded side).
    setup : Setup | None, default None
        The model whose Table 1 (``setup.thresholds``) gives the ranges; ``None`` for the default model.

    Returns
    -------
    dict
        ``{label: {column: [min, max]}}``; a column without an entry has no constraint.
        ``"Table 1"`` holds the thresholds of ``setup.thresholds``; each condition of
        ``robusthunt/data/paper/single_index_conditions.csv`` holds Table 1's ranges with its own index's
        range narrowed to the condition's.
    """
    table1 = {name: _span(shown[name].to_numpy(), c.min, c.max) for name, c in models.resolve(setup).thresholds.items()}
    out = {"Table 1": table1}
    for cond in load_conditions():
        ranges = dict(table1)
        lo, hi = table1[cond.index]
        clo, chi = _span(shown[cond.index].to_numpy(), cond.min, cond.max)
        ranges[cond.index] = [max(lo, clo), min(hi, chi)]
        out[f"{cond.name}: {INDEX_LABELS[cond.index]} in [{_bound(cond.min)}, {_bound(cond.max)}]"] = ranges
    return out


def _bound(v: float) -> str:
    return "…" if math.isinf(v) else f"{v:g}"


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
        Lines coloured by ζ_norm.
    """
    import plotly.graph_objects as go

    dims = []
    for c in COLUMNS:
        v = shown[c].to_numpy()
        label = f"{c} [{PARAMETER_UNIT[c]}]" if c in PARAMETER_UNIT else INDEX_LABELS[c]
        d = dict(label=label, values=[float(x) for x in v], range=[float(v.min()), float(v.max())])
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
    out.textContent = left + " of " + n + " designs remain";
    out.dataset.remaining = left;
    out.dataset.updates = Number(out.dataset.updates || 0) + 1;
  }
  function apply(name) {
    var ranges = spec.presets[name] || {}, upd = {};  // "No constraint": none
    spec.columns.forEach(function (c, i) { upd["dimensions[" + i + "].constraintrange"] = [ranges[c] || null]; });
    Plotly.restyle(gd, upd);
  }
  Plotly.newPlot(gd, spec.figure.data, spec.figure.layout, {responsive: true, displaylogo: false})
    .then(function () { update(); gd.on("plotly_restyle", update); });
  document.querySelectorAll("button[data-preset]").forEach(function (b) {
    b.addEventListener("click", function () { apply(b.getAttribute("data-preset")); });
  });
})();
"""


def page_html(shown: pd.DataFrame, static_prefix: str = "_static/", *, setup: Setup | None = None) -> str:
    """The HTML fragment of the explorer page: buttons, count, plot div and scripts.

    Parameters
    ----------
    shown : pandas.DataFrame
        The designs (:func:`designs`).
    static_prefix : str
        Where the page finds :data:`PLOTLY_JS`, relative to the page.
    setup : Setup | None, default None
        The model whose Table 1 gives the first preset (:func:`presets`); ``None`` for the default model.

    Returns
    -------
    str
        HTML for a ``raw`` block of ``docs/explorer.md``.
    """
    import html

    ps = presets(shown, setup=setup)
    fig = figure(shown, ps["Table 1"])
    spec = {"plot_id": PLOT_ID, "count_id": COUNT_ID, "columns": list(COLUMNS), "presets": ps,
            "figure": fig.to_plotly_json()}
    buttons = "\n".join(f'<button type="button" class="btn btn-sm btn-outline-primary" data-preset="{html.escape(k)}">'
                        f"{html.escape(k)}</button>" for k in [*ps, "No constraint"])
    n0 = count(shown, ps["Table 1"])
    return (f'<div class="rh-explorer-presets">{buttons}</div>\n'
            f'<p><strong id="{COUNT_ID}" data-remaining="{n0}">{n0} of {len(shown)} designs remain</strong></p>\n'
            f'<div id="{PLOT_ID}" style="width:100%;min-height:520px"></div>\n'
            f'<script src="{static_prefix}{PLOTLY_JS}"></script>\n'
            f"<script>{_SCRIPT % {'spec': json.dumps(spec, separators=(',', ':'))}}</script>\n")


def write(html_path: str | Path, static_dir: str | Path, n: int, seed: int, *, setup: Setup | None = None) -> dict:
    """Write the explorer's HTML fragment and plotly's JavaScript bundle (for ``make docs``).

    Files are rewritten only when their content changes (Sphinx then rebuilds nothing).

    Parameters
    ----------
    html_path : str or Path
        The HTML fragment (included by ``docs/explorer.md``).
    static_dir : str or Path
        Folder for :data:`PLOTLY_JS` (a Sphinx ``html_static_path`` entry).
    n, seed : int
        Size and seed of the random subsample (:func:`designs`).
    setup : Setup | None, default None
        The model whose Table 1 gives the first preset (:func:`presets`); ``None`` for the default model.

    Returns
    -------
    dict
        What the page states: ``shown``, ``full`` (designs with all four indices),
        ``n_sets`` and ``config_key`` of the shipped search, ``seed``, ``table1`` (designs
        inside the Table 1 ranges among those shown).
    """
    from plotly.offline import get_plotlyjs

    results, entry = shipped_search()
    shown, n_full = designs(results, n, seed)
    setup = models.resolve(setup)
    _write_if_changed(Path(html_path), page_html(shown, setup=setup))
    _write_if_changed(Path(static_dir) / PLOTLY_JS, get_plotlyjs())
    return {"shown": len(shown), "full": n_full, "n_sets": int(entry.get("n_sets", len(results))),
            "config_key": entry["config_key"], "seed": seed,
            "table1": count(shown, presets(shown, setup=setup)["Table 1"])}


def _write_if_changed(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")
