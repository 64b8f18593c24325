"""``python -m nmcpg_drake.cli``: the ``nmcpg`` command."""

import sys

from . import main

sys.exit(main())
