"""The one registry of the paper's outputs: which notebook writes which figure, table and
macro fragment.

The notebooks check their outputs against it (:func:`files`), the tests iterate it, and
the Makefile lists and checks it::

    python -m robusthunt.paper.outputs                 # every output, relative to paper/
    python -m robusthunt.paper.outputs --notebook 03_matching_rules
    python -m robusthunt.paper.outputs --check paper   # exit 1 naming what is missing or empty

Paths are relative to the output folder (``paper/`` by default): ``figures/<name>.pdf``
and ``.png``, ``tables/<name>.tex``, ``generated/numbers-<section>.json`` (the
notebook's macros) and ``generated/numbers.tex`` (all macros).
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

FIGURE_FORMATS = ("pdf", "png")
NUMBERS = "generated/numbers.tex"


@dataclasses.dataclass(frozen=True)
class NotebookOutputs:
    """What one notebook writes: figure names, table names, its macro fragment's section."""

    notebook: str
    figures: tuple[str, ...]
    tables: tuple[str, ...]
    section: str

    def files(self) -> list[str]:
        """Its files, relative to the output folder."""
        return ([f"figures/{f}.{e}" for f in self.figures for e in FIGURE_FORMATS]
                + [f"tables/{t}.tex" for t in self.tables]
                + [f"generated/numbers-{self.section}.json", NUMBERS])


#: notebook -> its outputs, in the order of the paper's sections
REGISTRY: dict[str, NotebookOutputs] = {o.notebook: o for o in (
    NotebookOutputs("00_identification", ("ident_profiles",), ("ident_candidates", "ident_chosen", "ident_table3"), "00"),
    NotebookOutputs("01_vehicle_model", ("fig_modes_nominal",),
                    ("appendix_vehicle", "assumptions_model", "modes_nominal"), "01"),
    NotebookOutputs("02_design_process", ("fig02_stages",), ("table1", "table2", "stages"), "02"),
    NotebookOutputs("03_matching_rules",
                    ("fig03_design_results", "fig04_kpx_csx_kncsx", "fig05_kpx_kpy_csy", "fig06_index_boxplots",
                     "fig07_first_condition", "fig08_second_condition", "fig09_third_condition",
                     "fig10_third_kpx_csy_kncsx"),
                    ("polylines", "repro_counts", "repro_rules_search"), "03"),
    NotebookOutputs("04_stability_analysis", ("fig11_root_loci_speed", "fig12_root_loci_conicity", "fig13_zeta_contours"),
                    ("table3", "repro_table3", "repro_sensitivity", "critical_speeds", "repro_rules_sets", "scorecard"),
                    "04"),
    NotebookOutputs("05_beyond_the_paper",
                    ("fig_beyond_sobol", "fig_beyond_std_par_check", "fig_beyond_evaluations_to_k",
                     "fig_beyond_hypervolume", "fig_beyond_pareto", "fig_beyond_interval_shares"),
                    ("beyond_sobol", "beyond_std_par_check", "beyond_runs", "beyond_evals_to_k", "beyond_statements"),
                    "05"),
)}

NOTEBOOKS: tuple[str, ...] = tuple(REGISTRY)
FIGURES: tuple[str, ...] = tuple(f for o in REGISTRY.values() for f in o.figures)
TABLES: tuple[str, ...] = tuple(t for o in REGISTRY.values() for t in o.tables)


def files(notebook: str | None = None) -> list[str]:
    """The output files of one notebook, or of all (each once), relative to the output folder."""
    chosen = [REGISTRY[notebook]] if notebook is not None else REGISTRY.values()
    return list(dict.fromkeys(f for o in chosen for f in o.files()))


def missing(root: str | Path, notebook: str | None = None) -> list[str]:
    """The registered files that are missing or empty under ``root``."""
    root = Path(root)
    return [f for f in files(notebook) if not (root / f).is_file() or (root / f).stat().st_size == 0]


def main(argv: list[str] | None = None) -> int:
    """List the outputs (one path a line), or ``--check ROOT`` them (exit 1 if any is missing)."""
    parser = argparse.ArgumentParser(prog="python -m robusthunt.paper.outputs", description=__doc__.split("\n\n")[0])
    parser.add_argument("--notebook", choices=NOTEBOOKS, help="only this notebook's outputs")
    parser.add_argument("--check", metavar="ROOT", help="check that every output exists under ROOT and is not empty")
    args = parser.parse_args(argv)
    if args.check is None:
        print("\n".join(files(args.notebook)))
        return 0
    bad = missing(args.check, args.notebook)
    if bad:
        print(f"outputs missing or empty under {args.check}: {', '.join(bad)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
