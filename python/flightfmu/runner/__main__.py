"""``python -m flightfmu.runner``: the command line."""

import sys

from .cli import main

sys.exit(main())
