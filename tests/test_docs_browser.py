"""The built documentation site in a real browser: headless Chromium (Debian's ``chromium``,
installed by ``make browser``) driven by playwright.

The start page, a notebook page and the design explorer load without console errors; the
explorer draws its parallel-coordinates plot; its count of remaining designs agrees with a
count done here (numpy, on the values the page holds) at the start (the Table 1 ranges), after
a range set through plotly's JavaScript API and after a preset button.  Each redraw of the plot
takes seconds in software WebGL, so the test makes two.
"""
import functools
import http.server
import math
import os
import shutil
import tempfile
import threading

import numpy as np
import pytest

from docs_site import built_site
from robusthunt.analysis.thresholds import load_conditions, load_thresholds
from robusthunt.names import INDEX_NAMES, PARAMETER_NAMES

pytestmark = pytest.mark.slow

CHROMIUM = os.environ.get("ROBUSTHUNT_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync"]
COLUMNS = PARAMETER_NAMES + INDEX_NAMES  # the explorer's axes, in order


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
        ctx = p.chromium.launch_persistent_context(profile, executable_path=CHROMIUM, headless=True, args=ARGS)
        try:
            yield ctx
        finally:
            ctx.close()


def open_page(browser, url):
    """Open ``url``; return (page, console errors and uncaught exceptions seen while loading)."""
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: errors.append(f"console.{m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(f"uncaught: {e}"))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    # generous: without a GPU Chromium draws WebGL in software, slowly on a busy machine
    response = page.goto(url, wait_until="load", timeout=180_000)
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
                           timeout=60_000)


def shown_count(page) -> int:
    text = page.text_content("#explorer-count")
    n, _, rest = text.partition(" of ")
    assert rest.endswith("designs remain"), text
    return int(n)


def test_explorer_plot_renders_and_counts(server, browser):
    page, errors = open_page(browser, f"{server}/explorer.html")
    page.wait_for_selector("#explorer-plot .parcoords", state="attached", timeout=60_000)
    assert page.locator("#explorer-plot canvas").count() > 0
    assert page.locator("#explorer-plot svg").count() > 0
    labels = page.evaluate("() => document.getElementById('explorer-plot').data[0].dimensions.map(d => d.label)")
    assert [lab.split(" [")[0] for lab in labels][:6] == list(PARAMETER_NAMES) and len(labels) == 10
    values = np.array(page.evaluate(
        "() => document.getElementById('explorer-plot').data[0].dimensions.map(d => Array.from(d.values))")).T
    assert values.shape[1] == 10 and 1000 <= len(values) <= 10_000
    assert page.text_content("#explorer-count").endswith(f"of {len(values)} designs remain")

    # start: the Table 1 thresholds (an unbounded side holds every design)
    table1 = {name: (c.min, c.max) for name, c in load_thresholds().items()}
    n_table1 = expected_count(values, table1)
    assert shown_count(page) == n_table1

    # a range set through plotly's API, as a brush would: the First Condition's zeta_low range
    i = COLUMNS.index("zeta_low")
    updated(page, lambda: page.evaluate(
        f"() => Plotly.restyle('explorer-plot', {{'dimensions[{i}].constraintrange': [[-0.40, -0.25]]}})"))
    narrowed = dict(table1, zeta_low=(-0.40, -0.25))
    assert shown_count(page) == expected_count(values, narrowed) < n_table1

    # a preset: the Third Condition = Table 1 with std_lambda narrowed
    third = next(c for c in load_conditions() if c.number == 3)
    updated(page, lambda: page.click(f"button[data-preset^='{third.name}']"))
    lo, hi = table1[third.index]
    ranges = dict(table1, **{third.index: (max(lo, third.min), min(hi, third.max))})
    assert shown_count(page) == expected_count(values, ranges) < n_table1
    assert not errors, errors
    page.close()


def test_unbounded_sides_are_open():
    """The count above relies on Table 1 having unbounded sides as infinities."""
    assert any(math.isinf(c.min) or math.isinf(c.max) for c in load_thresholds().values())
