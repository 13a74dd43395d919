"""``python -m pyrevolve.server WORLD --port P``: the simulator process."""

import sys

from .main import main

sys.exit(main())
