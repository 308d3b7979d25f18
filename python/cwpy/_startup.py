"""Ctrl-C while the command line starts (issue 13, class 8): ``import cwpy`` loads numpy and the
compiled core, a few hundred ms in which a SIGINT would print Python's KeyboardInterrupt
traceback. Imported first by ``cwpy/__init__.py``: in a ``cwpy`` command-line process (the console
script or ``python -m cwpy``) a SIGINT before :func:`cwpy.cli.main` runs ends the process with
the CLI's one line and status 130; :func:`restore` (called by ``main``) puts Python's own handler
back, so the long calls see ``KeyboardInterrupt`` as everywhere else. A program that imports
cwpy as a library is left alone."""

from __future__ import annotations

import os
import signal
import sys

#: Exit status of a run stopped by Ctrl-C (128 + SIGINT); cwpy.cli.EXIT_INTERRUPTED.
EXIT_INTERRUPTED = 130
#: The one line of an interrupted run (the same as cwpy.cli's).
MESSAGE = "cwpy: interrupted\n"


def is_cli_process() -> bool:
    """True when this process runs the ``cwpy`` console script or ``python -m cwpy``."""
    argv = getattr(sys, "orig_argv", None) or sys.argv
    name = os.path.basename(sys.argv[0]) if sys.argv else ""
    if name in ("cwpy", "cwpy.exe", "cwpy-script.py"):
        return True
    return any(a == "-m" and b == "cwpy" for a, b in zip(argv, argv[1:]))


def _exit_interrupted(signum, frame):  # noqa: ARG001 (signal handler signature)
    try:
        sys.stderr.write(MESSAGE)
        sys.stderr.flush()
    finally:
        os._exit(EXIT_INTERRUPTED)  # mid-import: nothing to clean up, no traceback


def install() -> None:
    """The start-up handler, in a command-line process whose SIGINT is Python's default."""
    if is_cli_process() and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _exit_interrupted)


def restore() -> None:
    """Python's own SIGINT handler again (KeyboardInterrupt), if the start-up one is set."""
    if signal.getsignal(signal.SIGINT) is _exit_interrupted:
        signal.signal(signal.SIGINT, signal.default_int_handler)


install()
