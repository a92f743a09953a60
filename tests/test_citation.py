"""LICENSE and CITATION.cff: present, well-formed, and citing the paper by its title."""
import re

import pytest

from robusthunt import paths

yaml = pytest.importorskip("yaml")

PAPER_TITLE = "Suspension Parameters Matching Design for Robust Hunting Stability of High-speed Train"


def test_citation_cff_names_this_project_and_the_paper():
    cff = yaml.safe_load((paths.ROOT / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0"
    for key in ("message", "title", "authors", "type", "license", "version"):
        assert cff.get(key), key
    assert cff["license"] == "MIT" and cff["type"] == "software"
    assert all(a.get("name") or a.get("family-names") for a in cff["authors"])
    (paper,) = [r for r in cff["references"] if r["type"] == "article"]
    assert paper["title"] == PAPER_TITLE
    assert paper["authors"] and "not given" in paper["authors"][0]["name"]
    # the title as the start page of the docs gives it (one title, spelt once)
    index = (paths.ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    assert PAPER_TITLE in re.sub(r"\s+", " ", index)


def test_license_is_mit_and_excludes_the_paper():
    text = (paths.ROOT / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("MIT License") and "Copyright (c) 2026 robusthunt contributors" in text
    assert "does not cover the original" in text and PAPER_TITLE.replace(" ", "") in re.sub(r"\s+", "", text)
