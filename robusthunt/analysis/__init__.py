"""Analysis of designs: robust indices, thresholds, design space, Table 3, the named models.

Owns the four robust indices of Table 1 (:mod:`.indices`), their thresholds and the
Section 3.2 conditions (:mod:`.thresholds`), the Table 2 design space (:mod:`.designspace`),
the named models :class:`~.models.Setup` (vehicle + hunting rule + index settings,
:mod:`.models`), the Table 3 comparison and its assumption sensitivity (:mod:`.table3`,
:mod:`.assumptions`), the verdicts against the published values (:mod:`.verdicts`) and the
accuracy check of the eigen-solver over the index conditions (:mod:`.eigen_check`).

``models`` (``Setup``) lives here, not at the top level: a ``Setup`` holds a vehicle and a
hunting rule (layer ``model``) and the index settings (:mod:`.indices`), so it cannot sit
below this layer, and everything that uses it (search, identification, beyond, paper, cli)
is above it.

Layer 2 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import the shared top-level modules, :mod:`robusthunt.model` and itself.
"""
