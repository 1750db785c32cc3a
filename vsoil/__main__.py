"""``python -m vsoil``: the same command line as ``vsoil`` (:mod:`vsoil.cli`)."""

import sys

from vsoil.cli import main

sys.exit(main())
