"""The examples run: the README's "Using the package" block and the numpydoc ``Examples`` of the
main public functions (the model object, the indices, ζ, the critical speed, the root loci, the
search) run as doctests with small inputs (50 perturbations of std(ζ_par), 200 designs)."""
import doctest
import importlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE

#: modules whose docstring examples run, and the functions that must have one
MODULES = {
    "robusthunt.model.setup": ["Setup"],
    "robusthunt.analysis.indices": ["robust_indices"],
    "robusthunt.model.stability": ["hunting_zeta", "critical_speed", "root_locus_speed", "root_locus_conicity"],
    "robusthunt.search.doe": ["run"],
}


def readme_block() -> str:
    """The python block under the README's "## Using the package" heading."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Using the package", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, flags=re.S)
    assert len(blocks) == 1, "the README's 'Using the package' section has one python block"
    return blocks[0]


def test_readme_example_runs():
    block = readme_block()
    test = doctest.DocTestParser().get_doctest(block, {}, "README.md: Using the package", "README.md", 0)
    assert len(test.examples) >= 5, "the README block is written as a doctest (>>> lines with their output)"
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    runner.run(test)
    assert runner.summarize(verbose=False).failed == 0


@pytest.mark.parametrize("module", sorted(MODULES))
def test_examples_of_the_main_functions_run(module):
    mod = importlib.import_module(module)
    for name in MODULES[module]:
        doc = getattr(mod, name).__doc__
        assert "Examples\n    --------" in doc and ">>>" in doc, f"{module}.{name}: no Examples section"
    result = doctest.testmod(mod, optionflags=FLAGS, report=True)
    assert result.attempted >= len(MODULES[module]) and result.failed == 0, result
