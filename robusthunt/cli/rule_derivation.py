"""``python -m robusthunt.cli.rule_derivation``: derive the default model's hunting-mode rule
(:mod:`robusthunt.forensics.rule_derivation`) from the modes of the model before its fit, write
``data/generated/physical/rule_derivation.json`` and print the values the rule file holds.

Progress goes to stderr.  Errors take the one path of every command line
(:func:`robusthunt.cli.errors.side_main`).
"""
from __future__ import annotations

import argparse
import json
import sys

from ..forensics import rule_derivation
from .errors import side_main


def _arguments(parser: argparse.ArgumentParser) -> None:
    del parser     # no options: the inputs are data/rule_derivation.toml's


def _body(args: argparse.Namespace) -> int:
    del args
    print("deriving the hunting rule from the prior model's population ...", file=sys.stderr, flush=True)
    out = rule_derivation.build()
    path = rule_derivation.write(out)
    print(f"wrote {path} (key {out['key']}, {out['seconds']} s)", file=sys.stderr)
    print(json.dumps(out["rule_file"], indent=1))
    return 0


main = side_main("robusthunt.cli.rule_derivation", __doc__, _arguments, _body, "0")

if __name__ == "__main__":
    raise SystemExit(main())
