"""The design search of Sections 2.3–3 and what runs over populations of sampled designs.

Owns the search run (:mod:`.doe`: sampling, computing the indices stage by stage, the
cached results file), the sequential filter of Fig. 2 and its stage bookkeeping
(:mod:`.sequential`, shared with the refilter and the forensics), its resumable run
directory (:mod:`.rundir`), the discrete statistics of the designs found
(:mod:`.discrete`), the population check of the hunting-mode rule on sampled designs
(:mod:`.population`) and the GPU variant of the eigen-solver with its self-check on
sampled designs (:mod:`.eigen_cuda`).

Layer 3 of ``model ← analysis ← search ← identification, beyond ← artefacts, forensics ←
paper ← cli``: may import the shared top-level modules, :mod:`robusthunt.model`,
:mod:`robusthunt.analysis` and itself.
"""
