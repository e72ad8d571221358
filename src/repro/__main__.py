"""``python -m repro``: the same command line as the ``repro`` console script."""

import sys

from repro.cli import main

sys.exit(main())
