"""A task function whose worker process dies the first time it sees a marker-less task."""

import os
from pathlib import Path


def die_once(task):
    marker, value = task
    if not Path(marker).exists():
        Path(marker).write_text("died")
        os._exit(1)  # the worker process vanishes without a result
    return float(value), {"pid": os.getpid()}
