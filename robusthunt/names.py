"""The names of the paper's quantities, defined once: indices, design parameters, units
and their LaTeX symbols.

Every other module (thresholds, indices, doe, the paper's tables, verdicts and plots)
reads these; none spells an index or a parameter symbol itself.

* Robust-stability indices (Table 1), in the order of Table 1: :data:`INDEX_NAMES`;
  LaTeX symbols :data:`INDEX_TEX`.
* Design parameters (Section 2.2, Table 2), in the order of every design array:
  :data:`PARAMETER_NAMES`, their units (the paper's: kN/mm, kN s/m)
  :data:`PARAMETER_UNITS`, LaTeX symbols :data:`PARAMETER_TEX`.
* The identification's values in the manuscript's words: :data:`IDENTIFIED_TEX`.
* The five intervals of Table 2: :data:`LEVELS`.
"""
from __future__ import annotations

#: the four robust-stability indices of Table 1, in the order of Table 1
INDEX_NAMES: tuple[str, ...] = ("zeta_low", "zeta_norm", "std_par", "std_lambda")
#: LaTeX symbol of each index (math mode included)
INDEX_TEX: dict[str, str] = {"zeta_low": r"$\zeta_{low}$", "zeta_norm": r"$\zeta_{norm}$",
                             "std_par": r"$\mathrm{std}(\zeta_{par})$",
                             "std_lambda": r"$\mathrm{std}(\zeta_{\lambda})$"}
#: the default evaluation order of the design search: cheap first (eigen-solves per
#: design: 1, 1, 26, 1000)
INDEX_ORDER: tuple[str, ...] = ("zeta_low", "zeta_norm", "std_lambda", "std_par")

#: the six design parameters (columns of every design array), as the paper names them
PARAMETER_NAMES: tuple[str, ...] = ("kpx", "kpy", "csx", "csy", "kncsx", "kncsy")
#: the unit of each design parameter at the public interface (the paper's units)
PARAMETER_UNITS: tuple[str, ...] = ("kN/mm", "kN/mm", "kN s/m", "kN s/m", "kN/mm", "kN/mm")
#: parameter name -> unit
PARAMETER_UNIT: dict[str, str] = dict(zip(PARAMETER_NAMES, PARAMETER_UNITS))
#: LaTeX symbol of each design parameter (math mode included)
PARAMETER_TEX: dict[str, str] = {"kpx": r"$k_{px}$", "kpy": r"$k_{py}$", "csx": r"$c_{sx}$", "csy": r"$c_{sy}$",
                                 "kncsx": r"$k_{ncsx}$", "kncsy": r"$k_{ncsy}$"}
#: a unit as LaTeX text (thin space in kN s/m)
UNIT_TEX: dict[str, str] = {"kN/mm": "kN/mm", "kN s/m": r"kN\,s/m"}

#: the identification's continuous and held values in the manuscript's words (math mode included)
IDENTIFIED_TEX: dict[str, str] = {"b_yd": r"$b_{yd}$", "creep_factor": "the factor on the Kalker coefficients",
                                  "carbody_roll_inertia": "the carbody roll inertia",
                                  "carbody_yaw_inertia": "the carbody yaw inertia",
                                  "h_c": r"$h_c$", "h_s": r"$h_s$", "h_ld": r"$h_{ld}$", "h_f": r"$h_f$"}

#: the five intervals of each parameter's range (Table 2), numbered 1-5
LEVELS: tuple[str, ...] = ("Min", "Small", "Medium", "Large", "Max")
