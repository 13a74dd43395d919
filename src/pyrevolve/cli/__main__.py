"""``python -m pyrevolve.cli``: the ``revolve`` command."""

import sys

from . import main

sys.exit(main())
