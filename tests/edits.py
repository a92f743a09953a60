"""Checked edits of a data file's text in tests: an edit that does not happen fails the test.

A plain ``text.replace(old, new)`` returns the text unchanged when ``old`` is not there (a
data file reworded, a value moved), and the test then checks the unedited file.
"""


def replaced(text: str, old: str, new: str, count: int = -1) -> str:
    """``text`` with ``old`` replaced by ``new`` (the first ``count``; -1: all).

    Parameters
    ----------
    text : str
        The file's text.
    old, new : str
        What to replace, and by what (different).
    count : int, default -1
        How many occurrences to replace; -1 for all.

    Returns
    -------
    str
        The edited text; AssertionError when ``old`` does not occur (nothing would change).
    """
    assert old != new, f"edit of {old!r} changes nothing"
    assert old in text, f"{old!r} is not in the text: the edit would not happen"
    return text.replace(old, new, count)
