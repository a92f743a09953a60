"""Compile the numba kernels once, before the xdist workers start (``tests/conftest.py``).

Both workers of ``make test`` would otherwise compile the same kernels at the same time, each
for about a minute of CPU, on a fresh clone (numba's on-disk cache, ``cache=True``, is empty
there).  Two processes, one per core, compile disjoint halves instead and write the cache the
workers then load.  Run as ``python tests/numba_warmup.py PART`` (PART 0 or 1); it computes a
few small results and prints the seconds it took.  A failure here costs nothing but time: the
tests compile what they need themselves.
"""
import sys
import time

import numpy as np


def warm(part: int) -> None:
    import robusthunt as rh

    setup = rh.load()
    s1 = np.array([[88.4, 5.92, 4009, 43.6, 6.67, 15.4]])
    small = setup.replace(settings=setup.settings.replace(n_par=4))
    if part == 0:
        # the index kernels (zeta at one condition, over the conicity grid, std(zeta_par)); the solver
        # is a run-time argument of every kernel, so one compile serves LAPACK and HQR
        rh.robust_indices(s1, setup=small)
    else:
        # the population's picks, the identification's many-rule kernel, the solver check
        from robusthunt.analysis import eigen_check
        from robusthunt.identification import fit
        from robusthunt.search import population
        population.picks(s1, 2, (setup.rule,), setup=setup)
        fit.predict(s1, [setup.rule], [small.settings], 2, setup=setup)
        eigen_check.check(n_designs=1, n_perturbed=0, scipy_reference=False)
        rh.hunting_zeta(s1, 350.0, 0.17)


if __name__ == "__main__":
    t = time.perf_counter()
    warm(int(sys.argv[1]))
    print(f"numba warm-up part {sys.argv[1]}: {time.perf_counter() - t:.0f} s")
