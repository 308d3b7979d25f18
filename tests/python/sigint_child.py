"""Child processes that a test interrupts with SIGINT (the Ctrl-C tests)."""
import signal


def sigint_default() -> None:
    """``preexec_fn`` of such a child: SIGINT back at its default disposition.

    A job that a non-interactive shell starts in the background (``cmd &``, ``nohup cmd &``, some
    CI runners) ignores SIGINT, its children inherit that, and Python leaves an ignored SIGINT
    ignored: the child would finish its long call and the test would fail for the runner's sake.
    """
    signal.signal(signal.SIGINT, signal.SIG_DFL)
