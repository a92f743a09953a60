"""The vehicle model: data, equations of motion, eigen-solver and hunting stability.

Owns the vehicle data (:mod:`.vehicle`, :mod:`.units`), the car's coordinates, bodies and
elements (:mod:`.car`, :mod:`.elements`, :mod:`.creep`), the state matrix
(:mod:`.statespace`), the hunting-mode rule (:mod:`.modes`), the eigen-solvers and batched
kernels (:mod:`.eigen`, :mod:`.kernels`) and the stability index ζ and critical speeds
(:mod:`.stability`).

Layer 1 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import only the shared top-level modules (``paths``, ``errors``,
``names``, ``store``, ``datafiles``) and itself (``tests/test_structure.py`` checks this).
"""
