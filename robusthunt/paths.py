"""Every file location that the package, notebooks, Makefile and tests share.

One source of paths (in the manner of showyourwork!'s ``paths.py``).  Two kinds of files:

* **package data** (:data:`PACKAGE_DATA`, ``robusthunt/data/``, read through
  :func:`importlib.resources.files`): what a user of the installed package needs, each named
  model's inputs (``models/<name>/``) and what the paper prints (``paper/``); the wheel carries
  them, so an installed package needs nothing outside itself;
* **the paper workflow's files** (:data:`DATA`, the repository's ``data/``): its inputs (the
  evidence, the criteria, the population check), the generated results
  (:data:`DATA_GENERATED`), the shipped results (``data/shipped/``), the measurements and the
  search cache (:data:`RESULTS`).  :data:`ROOT` is the repository root when the package is
  installed editable from a checkout (``make venv``); an installed wheel has no such files.

``data/README.md`` lists every file of both with its role and the code that reads or writes it.
"""
from __future__ import annotations

from importlib.resources import files
from pathlib import Path

# ------------------------------------------------------------------------------ package data
#: ``robusthunt/data/``: a real folder (wheels install unzipped), resolved through importlib.resources
PACKAGE_DATA = Path(str(files("robusthunt") / "data"))
#: each named model's inputs, one folder per model (:func:`model_files`)
MODELS_DIR = PACKAGE_DATA / "models"
#: what the paper prints (Tables 1-3, the counts, the single-index conditions, the search's size)
PAPER_DATA = PACKAGE_DATA / "paper"
DESIGN_SPACE = PAPER_DATA / "design_space.csv"
THRESHOLDS = PAPER_DATA / "thresholds.csv"
CONDITIONS = PAPER_DATA / "single_index_conditions.csv"
PAPER_TABLE3 = PAPER_DATA / "table3.csv"
PAPER_COUNTS = PAPER_DATA / "counts.csv"
PAPER_SEARCH = PAPER_DATA / "search.toml"

#: the generated file of a model's identified vehicle values, beside its hand-edited vehicle file
#: (merged over it on loading: :func:`robusthunt.model.vehicle.load_vehicle`)
IDENTIFIED_FILE = "identified.toml"

# --------------------------------------------------------------- the paper workflow (checkout)
ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "data"
#: generated results, one folder per model: identification results, population reports,
#: full-sample checks (``data/generated/<model>/``)
DATA_GENERATED = DATA / "generated"
EVIDENCE = DATA / "evidence.toml"
RESULTS = DATA / "results"
DOE_RESULTS = RESULTS / "doe.parquet"

NOTEBOOKS = ROOT / "notebooks"
RENDERED = ROOT / "docs" / "notebooks"
PAPER = ROOT / "paper"
FIGURES = PAPER / "figures"
TABLES = PAPER / "tables"
GENERATED = PAPER / "generated"
STYLE = Path(__file__).resolve().parent / "paper" / "robusthunt.mplstyle"


# ------------------------------------------------------------------------------ the models
#: the named models, each a folder ``robusthunt/data/models/<name>/`` with the same files:
#: ``vehicle.toml`` (hand-edited), ``identified.toml`` (generated, where values were
#: identified), ``hunting_rule.toml``, ``index_settings.toml`` and, where it was identified,
#: ``model_candidates.toml``; constants, never rebound (a model is an explicit
#: robusthunt.models.Setup, loaded by name).
#: "physical" (the default): the hunting-mode rule fixed by the physics before any fit, the
#: sampling conventions read from the text, the values the paper leaves out identified under
#: these constraints (notebooks/00_identification); "identified": the first identification (rule
#: and std(zeta_lambda) grid fitted too; its rule picks frame modes, its fit does not predict:
#: kept for comparison); "handbook": nothing fitted.
DEFAULT_MODEL = "physical"
IDENTIFIED = MODELS_DIR / "identified"
HANDBOOK = MODELS_DIR / "handbook"
PHYSICAL = MODELS_DIR / "physical"
MODELS = {name: (folder / "vehicle.toml", folder / "hunting_rule.toml", folder / "index_settings.toml")
          for name, folder in (("identified", IDENTIFIED), ("handbook", HANDBOOK), ("physical", PHYSICAL))}

# The "identified" model's files under their former names (the first identification's inputs
# and result; the default model is DEFAULT_MODEL, see model_files).
VEHICLE, HUNTING_RULE, INDEX_SETTINGS = MODELS["identified"]
MODEL_CANDIDATES = IDENTIFIED / "model_candidates.toml"
IDENTIFICATION = DATA_GENERATED / "identified" / "identification.json"


def model_files(name: str) -> tuple[Path, Path, Path]:
    """(vehicle, hunting rule, index settings) files of a named model (see :data:`MODELS`).

    Parameters
    ----------
    name : str
        Model name, a key of :data:`MODELS` (``"identified"``, ``"handbook"``, ``"physical"``).

    Returns
    -------
    vehicle : Path
        Its vehicle file (its generated ``identified.toml``, if any, lies beside it).
    rule : Path
        Its hunting-rule file.
    settings : Path
        Its index-settings file.
    """
    try:
        return MODELS[name]
    except KeyError:
        raise ValueError(f"model: unknown model {name!r}; known: {', '.join(MODELS)}") from None


def generated(name: str) -> Path:
    """The folder of a model's generated results, ``data/generated/<name>/``.

    Parameters
    ----------
    name : str
        Model name, a key of :data:`MODELS`.

    Returns
    -------
    Path
        The folder (its identification result, population report, full-sample check).
    """
    model_files(name)
    return DATA_GENERATED / name
