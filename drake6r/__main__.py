"""``python -m drake6r`` runs the command line."""

import sys

from drake6r.cli import main

sys.exit(main())
