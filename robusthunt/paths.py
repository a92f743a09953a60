"""Every file location that the package, notebooks, Makefile and tests share.

One source of paths (in the manner of showyourwork!'s ``paths.py``).  The package is
installed in editable mode, so :data:`ROOT` is the repository root.
"""
from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data"
VEHICLE = DATA / "vehicle.toml"
DESIGN_SPACE = DATA / "design_space.csv"
THRESHOLDS = DATA / "thresholds.csv"
CONDITIONS = DATA / "single_index_conditions.csv"
INDEX_SETTINGS = DATA / "index_settings.toml"
HUNTING_RULE = DATA / "hunting_rule.toml"
PAPER_TABLE3 = DATA / "paper_table3.csv"
PAPER_COUNTS = DATA / "paper_counts.csv"
RESULTS = DATA / "results"
DOE_RESULTS = RESULTS / "doe.parquet"

NOTEBOOKS = ROOT / "notebooks"
RENDERED = ROOT / "docs" / "notebooks"
PAPER = ROOT / "paper"
FIGURES = PAPER / "figures"
TABLES = PAPER / "tables"
GENERATED = PAPER / "generated"
STYLE = Path(__file__).resolve().parent / "paper" / "robusthunt.mplstyle"
