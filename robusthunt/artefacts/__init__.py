"""The files the project ships and derives: shipped results, computed tables, renderings.

Owns the shipped paper-size search results and their manifest (:mod:`.shipped`) with the
bit-for-bit comparison of two results tables (:mod:`.bitwise`), the
tables computed from them (:mod:`.computed`), the stamped notebook renderings
(:mod:`.rendered`), the documentation's design explorer (:mod:`.explorer`), the measured
wall times (:mod:`.measurements`) and the README's generated blocks (:mod:`.readme`).
The helpers every layer writes files with (atomic write, sha256, configuration key,
parquet metadata) are not here but in the top-level :mod:`robusthunt.store`, because the
search and the identification (below this layer) write files too.

Layer 5 (beside :mod:`robusthunt.forensics`, which it does not import) of ``model ←
analysis ← search ← identification, beyond ← artefacts, forensics ← paper ← cli``: may
import every layer below it and itself, never :mod:`robusthunt.paper` or
:mod:`robusthunt.cli`.
"""
