"""Analysis of designs: robust indices, thresholds, design space, Table 3, the named models.

Owns the four robust indices of Table 1 (:mod:`.indices`), their thresholds and the
Section 3.2 conditions (:mod:`.thresholds`), the Table 2 design space (:mod:`.designspace`),
the named models (:mod:`.models`), the Table 3 comparison and its assumption sensitivity (:mod:`.table3`,
:mod:`.assumptions`), the verdicts against the published values (:mod:`.verdicts`) and the
accuracy check of the eigen-solver over the index conditions (:mod:`.eigen_check`).

The model object ``Setup`` (vehicle, hunting rule, index settings, Table 1) is defined one
layer down, in :mod:`robusthunt.model.setup`, since the functions of :mod:`robusthunt.model.stability`
take it too; :mod:`.models` re-exports it with :func:`~.models.load` and :func:`~.models.resolve`,
and :mod:`.indices` and :mod:`.thresholds` re-export the index settings and Table 1 from
:mod:`robusthunt.model.index_settings` and :mod:`robusthunt.model.table1`.

Layer 2 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import the shared top-level modules, :mod:`robusthunt.model` and itself.
"""
