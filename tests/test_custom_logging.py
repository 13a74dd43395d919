"""pyrevolve.custom_logging: Revolve's loggers and create_logger."""

from __future__ import annotations

import io
import logging
import re
import subprocess
import sys
from pathlib import Path

import pytest

from pyrevolve import custom_logging
from pyrevolve.custom_logging import logger as logger_module
from pyrevolve.custom_logging.logger import create_logger, genotype_logger, logger

STAMP = r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d,\d{3}"


def test_revolve_logger(capsys: pytest.CaptureFixture[str]) -> None:
    assert logger is logging.getLogger("revolve") and logger.level == logging.DEBUG
    logger.debug("hello %s", "there")
    assert capsys.readouterr().out == "[revolve] DEBUG  hello there\n"


def test_module_import_works_both_ways(capsys: pytest.CaptureFixture[str]) -> None:
    # tutorials: `from pyrevolve.custom_logging import logger; logger.create_logger(...)`
    assert custom_logging.logger is logger_module
    assert logger_module.create_logger is create_logger
    logger_module.info("through the module")  # forwarded to the revolve logger
    assert logger_module.name == "revolve"
    assert capsys.readouterr().out == "[revolve] INFO  through the module\n"
    with pytest.raises(AttributeError):
        _ = logger_module.no_such_thing
    assert custom_logging.genotype_logger is genotype_logger


def test_create_logger_format_and_no_duplicates(capsys: pytest.CaptureFixture[str]) -> None:
    log = create_logger("exp_format")
    log.info("first")
    again = create_logger("exp_format")
    assert again is log
    again.warning("second")
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    assert re.fullmatch(rf"\[{STAMP} exp_format\] INFO     first", lines[0])
    assert re.fullmatch(rf"\[{STAMP} exp_format\] WARNING  second", lines[1])


def test_create_logger_with_handlers(capsys: pytest.CaptureFixture[str]) -> None:
    one, two = io.StringIO(), io.StringIO()
    log = create_logger("exp_handlers", level=logging.INFO, handlers=[logging.StreamHandler(one)])
    log.debug("hidden")
    log.info("shown")
    # as in the tutorial: a fresh handler on a second call replaces the first one
    create_logger("exp_handlers", handlers=logging.StreamHandler(two))
    log.info("again")
    assert one.getvalue().count("\n") == 1 and "shown" in one.getvalue()
    assert re.fullmatch(rf"\[{STAMP} exp_handlers\] INFO     again\n", two.getvalue())
    assert capsys.readouterr().out == ""
    assert len(log.handlers) == 1


def test_genotype_log_is_created_on_first_use(tmp_path: Path) -> None:
    code = (
        "import os\n"
        "from pyrevolve.custom_logging import genotype_logger\n"
        "print(os.path.exists('genotype.log'))\n"
        "genotype_logger.info('mutation: swap')\n"
        "print(os.path.exists('genotype.log'))\n"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=True
    )
    assert result.stdout.split() == ["False", "True"]
    assert (tmp_path / "genotype.log").read_text() == "mutation: swap\n"
