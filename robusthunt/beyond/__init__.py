"""Beyond the paper: Sobol' sensitivity indices and NSGA-II against the design search.

Owns the global sensitivity analysis (:mod:`.gsa`, Sobol' indices) and the multi-objective
optimisation (:mod:`.moo`, NSGA-II) with its comparison to the search (:mod:`.moo_compare`).

Layer 4 (beside :mod:`robusthunt.identification`, which it does not import) of ``model ←
analysis ← search ← identification, beyond ← artefacts, forensics ← paper ← cli``: may
import the shared top-level modules, :mod:`robusthunt.model`, :mod:`robusthunt.analysis`,
:mod:`robusthunt.search` and itself.
"""
