"""Identification of the values the paper leaves out, from the paper's own evidence.

Owns the evidence catalogue (:mod:`.evidence`), the fit: a choice's model and loss, the
grid and the refinement (:mod:`.fit`), the identification: cross-validation, profiles and
result (:mod:`.identify`), the checks of a result that are not part of its fit
(:mod:`.checks`), the acceptance table (:mod:`.acceptance`) and the generated vehicle
file of the identified model (:mod:`.vehicle_file`).

Layer 4 (beside :mod:`robusthunt.beyond`, which it does not import) of ``model ← analysis ←
search ← identification, beyond ← artefacts, forensics ← paper ← cli``: may import the
shared top-level modules, :mod:`robusthunt.model`, :mod:`robusthunt.analysis`,
:mod:`robusthunt.search` and itself.
"""
