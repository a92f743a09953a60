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
EVIDENCE = DATA / "evidence.toml"
MODEL_CANDIDATES = DATA / "model_candidates.toml"
IDENTIFICATION = DATA / "identification.json"
HANDBOOK = DATA / "handbook"
PHYSICAL = DATA / "physical"
RESULTS = DATA / "results"
DOE_RESULTS = RESULTS / "doe.parquet"

NOTEBOOKS = ROOT / "notebooks"
RENDERED = ROOT / "docs" / "notebooks"
PAPER = ROOT / "paper"
FIGURES = PAPER / "figures"
TABLES = PAPER / "tables"
GENERATED = PAPER / "generated"
STYLE = Path(__file__).resolve().parent / "paper" / "robusthunt.mplstyle"


#: the named models: (vehicle file, hunting-rule file, index-settings file); constants, never
#: rebound (a model is an explicit robusthunt.models.Setup, loaded by name).
#: "physical" (the default): the hunting-mode rule fixed by the physics before any fit, the
#: sampling conventions read from the text, the values the paper leaves out identified under
#: these constraints (data/physical/, notebooks/00_identification); "identified": the first
#: identification (rule and std(zeta_lambda) grid fitted too; its rule picks frame modes, its
#: fit does not predict: kept for comparison); "handbook": nothing fitted.
DEFAULT_MODEL = "physical"
MODELS = {
    "identified": (VEHICLE, HUNTING_RULE, INDEX_SETTINGS),
    "handbook": (HANDBOOK / "vehicle.toml", HANDBOOK / "hunting_rule.toml", HANDBOOK / "index_settings.toml"),
    "physical": (PHYSICAL / "vehicle.toml", PHYSICAL / "hunting_rule.toml", PHYSICAL / "index_settings.toml"),
}


def model_files(name: str) -> tuple[Path, Path, Path]:
    """(vehicle, hunting rule, index settings) files of a named model (see :data:`MODELS`).

    Parameters
    ----------
    name : str
        Model name, a key of :data:`MODELS` (``"identified"``, ``"handbook"``, ``"physical"``).

    Returns
    -------
    vehicle : Path
        Its vehicle file.
    rule : Path
        Its hunting-rule file.
    settings : Path
        Its index-settings file.
    """
    try:
        return MODELS[name]
    except KeyError:
        raise ValueError(f"model: unknown model {name!r}; known: {', '.join(MODELS)}") from None
