"""Entry point of ``python -m robusthunt`` (see :mod:`robusthunt.cli`)."""
import sys

from .cli import main

sys.exit(main())
