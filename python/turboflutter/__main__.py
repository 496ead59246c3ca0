"""``python -m turboflutter``: the turboflutter command (see turboflutter.cli)."""

import sys

from .cli import main

sys.exit(main())
