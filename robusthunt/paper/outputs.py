"""The one registry of the paper's outputs: which notebook writes which figure, table and
macro fragment.

The notebooks check their outputs against it (:func:`files`), the tests iterate it, and
the Makefile lists and checks it::

    python -m robusthunt.cli.outputs                 # every output, relative to paper/
    python -m robusthunt.cli.outputs --notebook 03_matching_rules
    python -m robusthunt.cli.outputs --check paper   # exit 1 naming what is missing or empty

Paths are relative to the output folder (``paper/`` by default): ``figures/<name>.pdf``
and ``.png``, ``tables/<name>.tex``, ``generated/numbers-<section>.json`` (the
notebook's macros) and ``generated/numbers.tex`` (all macros).
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

FIGURE_FORMATS = ("pdf", "png")
NUMBERS = "generated/numbers.tex"


@dataclasses.dataclass(frozen=True)
class NotebookOutputs:
    """What one notebook writes: figure names, table names, its macro fragment's section
    (and any further fragments, e.g. notebook 03's ``forensics``).

    Parameters
    ----------
    notebook : str
        The notebook's name, e.g. ``"03_matching_rules"``.
    figures : tuple[str, ...]
        Its figure names.
    tables : tuple[str, ...]
        Its table names.
    section : str
        Its macro fragment's section, e.g. ``"03"``.
    extra_sections : tuple[str, ...], default ()
        Further fragments it writes.
    """

    notebook: str
    figures: tuple[str, ...]
    tables: tuple[str, ...]
    section: str
    extra_sections: tuple[str, ...] = ()

    def files(self) -> list[str]:
        """Its files, relative to the output folder.

        Returns
        -------
        list[str]
            Figures, tables and macro fragments.
        """
        return ([f"figures/{f}.{e}" for f in self.figures for e in FIGURE_FORMATS]
                + [f"tables/{t}.tex" for t in self.tables]
                + [f"generated/numbers-{s}.json" for s in (self.section, *self.extra_sections)] + [NUMBERS])


#: notebook -> its outputs, in the order of the paper's sections
REGISTRY: dict[str, NotebookOutputs] = {o.notebook: o for o in (
    NotebookOutputs("00_identification", ("ident_profiles",),
                    ("ident_candidates", "ident_chosen", "ident_table3", "ident_prediction"), "00"),
    NotebookOutputs("01_vehicle_model", ("fig01_model", "fig_modes_nominal"),
                    ("appendix_vehicle", "assumptions_model", "modes_nominal", "families", "readings"), "01"),
    NotebookOutputs("02_design_process", ("fig02_stages",), ("table1", "table2", "stages"), "02"),
    NotebookOutputs("03_matching_rules",
                    ("fig03_design_results", "fig04_kpx_csx_kncsx", "fig05_kpx_kpy_csy", "fig06_index_boxplots",
                     "fig07_first_condition", "fig08_second_condition", "fig09_third_condition",
                     "fig10_third_kpx_csy_kncsx"),
                    ("polylines", "repro_counts", "repro_rules_search", "forensics_funnel", "forensics_counts"), "03",
                    ("forensics",)),
    NotebookOutputs("04_stability_analysis",
                    ("fig11_root_loci_speed", "fig12_root_loci_conicity", "fig13_zeta_contours"),
                    ("table3", "repro_table3", "repro_sensitivity", "critical_speeds", "repro_rules_sets", "scorecard"),
                    "04", ("claims",)),
    NotebookOutputs("05_beyond_the_paper",
                    ("fig_beyond_sobol", "fig_beyond_std_par_check", "fig_beyond_evaluations_to_k",
                     "fig_beyond_hypervolume", "fig_beyond_pareto", "fig_beyond_interval_shares"),
                    ("beyond_sobol", "beyond_std_par_check", "beyond_runs", "beyond_evals_to_k", "beyond_statements"),
                    "05"),
)}

#: the paper's number of each output that shows what a table or figure of the paper shows
#: (from the paper's captions; main.tex keeps these numbers, every other table and figure is
#: numbered S1, S2, ... in the body and A.1, B.1, ... in the appendices)
PAPER_NUMBERS: dict[str, str] = {
    "table1": "Table 1", "table2": "Table 2", "table3": "Table 3",
    "fig01_model": "Fig. 1", "fig02_stages": "Fig. 2", "fig03_design_results": "Fig. 3",
    "fig04_kpx_csx_kncsx": "Fig. 4", "fig05_kpx_kpy_csy": "Fig. 5", "fig06_index_boxplots": "Fig. 6",
    "fig07_first_condition": "Fig. 7", "fig08_second_condition": "Fig. 8", "fig09_third_condition": "Fig. 9",
    "fig10_third_kpx_csy_kncsx": "Fig. 10", "fig11_root_loci_speed": "Fig. 11",
    "fig12_root_loci_conicity": "Fig. 12", "fig13_zeta_contours": "Fig. 13",
}

#: the function that draws each figure (named in its caption in main.tex)
DRAWN_BY: dict[str, str] = {
    "ident_profiles": "robusthunt.paper.plots_identify.identification_profiles",
    "fig01_model": "robusthunt.paper.plots_model.model_figure",
    "fig_modes_nominal": "robusthunt.paper.plots_stability.mode_shares",
    "fig02_stages": "robusthunt.paper.plots.search_funnel",
    "fig03_design_results": "robusthunt.paper.plots.design_results",
    "fig04_kpx_csx_kncsx": "robusthunt.paper.plots.bar3d_counts",
    "fig05_kpx_kpy_csy": "robusthunt.paper.plots.bar3d_counts",
    "fig06_index_boxplots": "robusthunt.paper.plots.index_boxplots",
    "fig07_first_condition": "robusthunt.paper.plots.condition_designs",
    "fig08_second_condition": "robusthunt.paper.plots.condition_designs",
    "fig09_third_condition": "robusthunt.paper.plots.condition_designs",
    "fig10_third_kpx_csy_kncsx": "robusthunt.paper.plots.bar3d_counts",
    "fig11_root_loci_speed": "robusthunt.paper.plots_stability.root_loci",
    "fig12_root_loci_conicity": "robusthunt.paper.plots_stability.root_loci",
    "fig13_zeta_contours": "robusthunt.paper.plots_stability.zeta_contours",
    "fig_beyond_sobol": "robusthunt.paper.plots_beyond.sobol_bars",
    "fig_beyond_std_par_check": "robusthunt.paper.plots_beyond.std_par_check",
    "fig_beyond_evaluations_to_k": "robusthunt.paper.plots_beyond.found_curves",
    "fig_beyond_hypervolume": "robusthunt.paper.plots_beyond.hypervolume_curves",
    "fig_beyond_pareto": "robusthunt.paper.plots_beyond.pareto_front",
    "fig_beyond_interval_shares": "robusthunt.paper.plots_beyond.interval_shares",
}

NOTEBOOKS: tuple[str, ...] = tuple(REGISTRY)
FIGURES: tuple[str, ...] = tuple(f for o in REGISTRY.values() for f in o.figures)
TABLES: tuple[str, ...] = tuple(t for o in REGISTRY.values() for t in o.tables)


def files(notebook: str | None = None) -> list[str]:
    """The output files of one notebook, or of all (each once), relative to the output folder.

    Parameters
    ----------
    notebook : str | None, default None
        A notebook's name; ``None`` for all.

    Returns
    -------
    list[str]
        The files.
    """
    chosen = [REGISTRY[notebook]] if notebook is not None else REGISTRY.values()
    return list(dict.fromkeys(f for o in chosen for f in o.files()))


def missing(root: str | Path, notebook: str | None = None) -> list[str]:
    """The registered files that are missing or empty under ``root``.

    Parameters
    ----------
    root : str | Path
        The output folder.
    notebook : str | None, default None
        A notebook's name; ``None`` for all.

    Returns
    -------
    list[str]
        The missing or empty files.
    """
    root = Path(root)
    return [f for f in files(notebook) if not (root / f).is_file() or (root / f).stat().st_size == 0]
