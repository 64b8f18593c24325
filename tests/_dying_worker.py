"""A task function whose worker process dies the first time it sees a marker-less task."""

import os
from pathlib import Path


def die_once(task):
    marker, value = task
    if not Path(marker).exists():
        Path(marker).write_text("died")
        os._exit(1)  # the worker process vanishes without a result
    return float(value), {"pid": os.getpid()}


def report_pid_and_sleep(task):
    """Writes the worker's pid to the file ``task`` and sleeps (a long trial)."""
    import time
    Path(task).write_text(str(os.getpid()))
    time.sleep(120)
    return 0.0, {}
