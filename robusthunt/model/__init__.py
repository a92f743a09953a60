"""The vehicle model: data, equations of motion, eigen-solver and hunting stability.

Owns the vehicle data (:mod:`.vehicle`, :mod:`.units`), the car's coordinates, bodies and
elements (:mod:`.car`, :mod:`.elements`, :mod:`.creep`), the state matrix
(:mod:`.statespace`), the hunting-mode rule (:mod:`.modes`), the eigen-solvers and batched
kernels (:mod:`.eigen`, :mod:`.kernels`), the stability index ζ and critical speeds
(:mod:`.stability`), and the model object :class:`~.setup.Setup` (:mod:`.setup`: vehicle, hunting
rule, index settings of :mod:`.index_settings`, Table 1 of :mod:`.table1`), passed as ``setup`` to
every public compute function; :func:`.setup.resolve` is the one place where ``None`` becomes the
default model.  ``Setup`` lives in this, the lowest, layer because :mod:`.stability` takes it too.

Layer 1 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import only the shared top-level modules (``paths``, ``errors``,
``names``, ``store``, ``datafiles``) and itself (``tests/test_structure.py`` checks this).
"""
