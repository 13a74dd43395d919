#!/usr/bin/env python3
"""Revolve's launcher: ``./revolve.py [options] --manager FILE.py`` (see pyrevolve.launcher)."""

import importlib.util
import pathlib
import sys

if importlib.util.find_spec("pyrevolve") is None:  # not installed: use this checkout's src/
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent / "src"))

from pyrevolve.launcher import main

if __name__ == "__main__":
    sys.exit(main())
