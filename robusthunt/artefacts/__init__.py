"""The files the project ships and derives: shipped results, computed tables, renderings.

Owns the shipped paper-size search results and their manifest (:mod:`.shipped`) with the
bit-for-bit comparison of two results tables (:mod:`.bitwise`) and the re-keying of a
results file after its rows are recomputed (:mod:`.rekey`), the
tables computed from them (:mod:`.computed`), the stamped notebook renderings
(:mod:`.rendered`), the documentation's design explorer (:mod:`.explorer`), the measured
wall times (:mod:`.measurements`) and the README's generated blocks (:mod:`.readme`).
The helpers every layer writes files with (atomic write, sha256, the JSON cache, parquet
metadata) are not here but in the top-level :mod:`robusthunt.store`, and the one key of
every artefact in :mod:`robusthunt.key`, because the search and the identification (below
this layer) write and key files too.

Layer 5 (beside :mod:`robusthunt.forensics`, which it does not import) of ``model ←
analysis ← search ← identification, beyond ← artefacts, forensics ← paper ← cli``: may
import every layer below it and itself, never :mod:`robusthunt.paper` or
:mod:`robusthunt.cli`.
"""
