"""The built documentation site in a real browser: headless Chromium (Debian's ``chromium``,
installed by ``make browser``) driven by playwright.

The start page, a notebook page and the design explorer load without console errors; the
explorer draws its parallel-coordinates plot of every design of the shipped search that passes
Table 1, and each preset's count equals the count of the manuscript computed here
from the shipped search (the designs marked ``passed``; notebook 03's condition groups), after
a click on its button; a range set through plotly's JavaScript API is counted as numpy counts
it.  Each redraw takes seconds in software WebGL; the test reports their times.  At 1,400 px
every page of the site fits its main column (no element sticks out of it unless a scrolling
box inside the column holds it) and the leaf pages have a working "Section Navigation";
screenshots go to ``build/docs-screenshots/`` to be looked at.
"""
import functools
import http.server
import math
import os
import shutil
import tempfile
import threading
import time

import numpy as np
import pandas as pd
import pytest

from docs_site import built_site
from robusthunt import paths
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.artefacts import shipped
from robusthunt.names import INDEX_NAMES, PARAMETER_NAMES
from robusthunt.paper import rules
from robusthunt.search import discrete

pytestmark = pytest.mark.slow

CHROMIUM = os.environ.get("ROBUSTHUNT_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
COLUMNS = PARAMETER_NAMES + INDEX_NAMES  # the explorer's axes, in order
WIDTH = 1400  # px, the window the pages must fit


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """The built site served over HTTP on 127.0.0.1 (a free port)."""
    root = built_site(tmp_path_factory)
    handler = functools.partial(_QuietHandler, directory=str(root))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def browser():
    """A fresh headless Chromium profile (playwright cannot download browsers here)."""
    sync_api = pytest.importorskip("playwright.sync_api")
    if not os.path.isfile(CHROMIUM):
        pytest.skip(f"chromium not found ({CHROMIUM}): run `make browser` (as root on Debian: "
                    "apt-get install chromium), or set ROBUSTHUNT_CHROMIUM")
    with sync_api.sync_playwright() as p, tempfile.TemporaryDirectory() as profile:
        ctx = p.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, headless=True, args=ARGS,
                                                    viewport={"width": WIDTH, "height": 900})
        try:
            yield ctx
        finally:
            ctx.close()


SCREENSHOTS = paths.ROOT / "build" / "docs-screenshots"


def open_page(browser, url):
    """Open ``url`` (in the 1,400 px window); return (page, console errors and uncaught exceptions while loading)."""
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(f"uncaught: {e}"))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    # generous: without a GPU Chromium draws WebGL in software, slowly on a busy machine
    response = page.goto(url, wait_until="domcontentloaded", timeout=300_000)
    assert response is not None and response.ok, url
    page.wait_for_timeout(300)  # late scripts (theme, MathJax start-up)
    return page, errors


@pytest.mark.parametrize("path", ["index.html", "notebooks/02_design_process.html", "model.html"])
def test_pages_load_without_console_errors(server, browser, path):
    page, errors = open_page(browser, f"{server}/{path}")
    assert page.title(), path
    if path == "model.html":  # MathJax (served by the site itself) typesets the equations
        page.wait_for_selector("mjx-container", state="attached", timeout=60_000)
    assert not errors, errors
    page.close()


def expected_count(values: np.ndarray, ranges: dict[str, tuple[float, float]]) -> int:
    """Designs (rows of ``values``, columns :data:`COLUMNS`) inside every closed range."""
    ok = np.ones(len(values), dtype=bool)
    for name, (lo, hi) in ranges.items():
        v = values[:, COLUMNS.index(name)]
        ok &= (v >= lo) & (v <= hi)
    return int(ok.sum())


def updated(page, action) -> None:
    """Run ``action`` and wait until the page has recounted (its update counter moved on)."""
    n = page.evaluate("() => Number(document.getElementById('explorer-count').dataset.updates || 0)")
    action()
    page.wait_for_function(f"() => Number(document.getElementById('explorer-count').dataset.updates || 0) > {n}",
                           timeout=300_000)


def shown_count(page) -> int:
    text = page.text_content("#explorer-count")
    n, _, rest = text.partition(" of ")
    assert rest.endswith("designs remain"), text
    return int(n.replace(",", ""))


def manuscript_counts() -> dict:
    """Each preset's count as the manuscript makes it, from the shipped search of the current default model."""
    results = pd.read_parquet(shipped.lookup(shipped.paper_key()))
    passed = results[results["passed"].astype(bool)]
    groups = rules.condition_groups(passed, load_conditions())
    return {"Table 1": len(passed), **{c.name: len(groups[c.number]) for c in load_conditions()},
            "shown": len(passed)}


def test_explorer_presets_give_the_manuscripts_counts(server, browser):
    page, errors = open_page(browser, f"{server}/explorer.html")
    t0 = time.perf_counter()
    page.wait_for_function("() => Number(document.getElementById('explorer-count').dataset.updates || 0) > 0",
                           timeout=300_000)                 # drawn and counted
    seconds = {"first drawing": round(time.perf_counter() - t0, 1)}
    assert page.locator("#explorer-plot canvas").count() > 0
    assert page.locator("#explorer-plot svg").count() > 0
    labels = page.evaluate("() => document.getElementById('explorer-plot').data[0].dimensions.map(d => d.label)")
    assert [lab.split(" [")[0] for lab in labels][:6] == list(PARAMETER_NAMES) and len(labels) == 10
    values = np.array(page.evaluate(
        "() => document.getElementById('explorer-plot').data[0].dimensions.map(d => Array.from(d.values))")).T
    want = manuscript_counts()
    assert values.shape == (want["shown"], 10)              # every design that passes Table 1
    assert shown_count(page) == want["Table 1"]              # start: the Table 1 ranges

    # the preset table: our counts and the paper's (robusthunt/data/paper/counts.csv)
    paper = dict(zip(discrete.load_paper_counts()["condition"], discrete.load_paper_counts()["paper_count"]))
    for c in load_conditions():
        row = page.locator("table.rh-explorer-presets tr", has=page.locator(f"button[data-preset='{c.name}']"))
        cells = [t.strip().replace(",", "") for t in row.locator("td").all_text_contents()]
        assert cells[2:] == [str(want[c.name]), str(paper[c.number])], c.name

    # a range set through plotly's API, as a brush would: the First Condition's zeta_low range
    table1 = {name: (c.min, c.max) for name, c in load_thresholds().items()}
    i = COLUMNS.index("zeta_low")
    updated(page, lambda: page.evaluate(
        f"() => Plotly.restyle('explorer-plot', {{'dimensions[{i}].constraintrange': [[-0.40, -0.25]]}})"))
    assert shown_count(page) == expected_count(values, dict(table1, zeta_low=(-0.40, -0.25)))

    # every preset, clicked: the manuscript's count; each redraw timed
    for name in [c.name for c in load_conditions()] + ["Table 1", "No constraint"]:
        t0 = time.perf_counter()
        updated(page, lambda name=name: page.click(f"button[data-preset='{name}']", timeout=300_000))
        seconds[name] = round(time.perf_counter() - t0, 1)
        assert shown_count(page) == (want["shown"] if name == "No constraint" else want[name]), name
    print(f"explorer: {want['shown']:,} designs; seconds (software WebGL): {seconds}")
    assert not errors, errors
    page.close()


def test_leaf_pages_have_a_section_navigation(server, browser):
    """A top-level page without child pages lists the site in its "Section Navigation", itself marked."""
    for path, title in (("explorer.html", "Design explorer"), ("model.html", "The model")):
        page, errors = open_page(browser, f"{server}/{path}")
        links = page.locator(".bd-sidebar-primary nav.bd-docs-nav a")
        assert links.count() >= 4, path
        current = page.locator(".bd-sidebar-primary nav.bd-docs-nav li.active > a, "
                               ".bd-sidebar-primary nav.bd-docs-nav a.current")
        assert title in current.first.text_content(), path
        assert not errors, errors
        page.close()


#: JavaScript: the elements that stick out of the main column (article.bd-article) on the right,
#: unless a box inside the column that scrolls or clips holds them; and the page's own width
OVERFLOW_JS = """() => {
  const art = document.querySelector('article.bd-article');
  const right = art.getBoundingClientRect().right + 1;
  const out = [];
  for (const el of art.querySelectorAll('*')) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.right <= right) continue;
    let a = el.parentElement, held = false;
    for (; a && a !== art; a = a.parentElement) {
      const ox = getComputedStyle(a).overflowX;
      if (['auto', 'scroll', 'hidden', 'clip'].includes(ox) && a.getBoundingClientRect().right <= right) {
        held = true;
        break;
      }
    }
    if (!held) out.push(el.tagName.toLowerCase() + (el.id ? '#' + el.id : '') + ' +'
                        + Math.round(r.right - right) + 'px');
  }
  const tables = [...art.querySelectorAll('div.cell_output table')];
  return {out: out.slice(0, 12), n_out: out.length, column: Math.round(art.getBoundingClientRect().width),
          page: [document.documentElement.scrollWidth, window.innerWidth],
          wide_tables: tables.map(t => Math.round(t.getBoundingClientRect().width)).filter(w => w > art.clientWidth+1),
          tables: tables.length};
}"""


def site_pages(root) -> list[str]:
    """The pages of the built site that a reader reads (not the API pages, search, index)."""
    pages = ["index.html", "model.html", "explorer.html", "maintainers.html", "notebooks.html"]
    return pages + sorted(f"notebooks/{p.name}" for p in (root / "notebooks").glob("[0-9]*.html"))


def test_pages_fit_their_column_at_1400_px(server, browser, tmp_path_factory):
    """Code wraps inside its box, wide outputs scroll inside their cell, the notebooks' tables
    fit the column (``wide_tables``: the widths, px, of those that do not); a screenshot of
    every page (build/docs-screenshots/)."""
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    problems = {}
    for path in site_pages(built_site(tmp_path_factory)):
        page, _ = open_page(browser, f"{server}/{path}")
        if path == "explorer.html":
            page.wait_for_selector("#explorer-plot .parcoords", state="attached", timeout=300_000)
        fit = page.evaluate(OVERFLOW_JS)
        page.screenshot(path=str(SCREENSHOTS / (path.replace("/", "_") + ".png")), full_page=True, timeout=120_000)
        if fit["n_out"] or fit["page"][0] > fit["page"][1] or fit["wide_tables"]:
            problems[path] = fit
        page.close()
    assert not problems, {p: f["wide_tables"] for p, f in problems.items()} or problems


def test_unbounded_sides_are_open():
    """The count above relies on Table 1 having unbounded sides as infinities."""
    assert any(math.isinf(c.min) or math.isinf(c.max) for c in load_thresholds().values())
