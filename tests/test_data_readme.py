"""data/README.md lists every data file, of data/ and of the package data robusthunt/data/, with its role.

A row of its tables starts with the file (or a glob of files, e.g. ``data/shipped/doe-*.parquet``)
in backticks, then its role.  Every file on disk must match a row, every row must match a file,
and every row names roles of the README's list.
"""
import fnmatch
import re
from pathlib import Path

from robusthunt import paths

README = paths.DATA / "README.md"
ROLES = {"input", "paper", "reference", "generated", "shipped", "measurement", "cache", "documentation"}
ROW = re.compile(r"^\| `((?:robusthunt/)?data/[^`]+)` \| ([^|]+) \|", re.M)
#: git-ignored: the search cache (listed as a pattern, may be empty or absent)
OPTIONAL = ("data/results/*",)


def _rows(readme: Path = README) -> dict[str, str]:
    rows = dict(ROW.findall(readme.read_text(encoding="utf-8")))
    assert len(rows) > 20, f"no table rows found in {readme}"
    return rows


def _files() -> list[str]:
    found = []
    for top in (paths.DATA, paths.PACKAGE_DATA):
        for p in top.rglob("*"):
            if p.is_file() and "__pycache__" not in p.parts:
                found.append(p.relative_to(paths.ROOT).as_posix())
    return sorted(found)


def _missing(readme: Path = README) -> list[str]:
    rows = _rows(readme)
    return [f for f in _files() if not any(fnmatch.fnmatchcase(f, pattern) for pattern in rows)]


def _absent(readme: Path = README) -> list[str]:
    files = _files()
    return [pattern for pattern in _rows(readme) if pattern not in OPTIONAL
            and not any(fnmatch.fnmatchcase(f, pattern) for f in files)]


def test_every_data_file_is_listed():
    assert not _missing(), f"data/README.md does not list: {_missing()}"


def test_every_listed_file_exists():
    assert not _absent(), f"data/README.md lists files that do not exist: {_absent()}"


def test_every_row_names_a_role():
    bad = {f: role for f, role in _rows().items() if not {w.strip() for w in re.split(r"[,+]", role)} <= ROLES}
    assert not bad, f"rows with an unknown role: {bad}"


def test_the_checks_see_a_missing_and_a_stale_row(tmp_path):
    """A README without the row of a file, and with a row for a file that is not there, fails both checks."""
    text = README.read_text(encoding="utf-8")
    row = "| `data/evidence.toml` |"
    assert text.count(row) == 1
    edited = tmp_path / "README.md"
    edited.write_text(text.replace(row, "| `data/evidence-gone.toml` |"), encoding="utf-8")
    assert _missing(edited) == ["data/evidence.toml"]
    assert _absent(edited) == ["data/evidence-gone.toml"]
