#!/usr/bin/python3
"""The paper's scene reduced to one rigid, commensurate column: the command line of
tribo_sph.rigid_column (python/tribo_sph in the repository, where its description is; source
build/env.sh to put it on PYTHONPATH).  --help lists the options."""
import sys

try:
    from tribo_sph.rigid_column import main
except ImportError as e:
    raise SystemExit("rigid_column.py: %s; source build/env.sh (it puts the repository's "
                     "python/ on PYTHONPATH)" % e)

if __name__ == "__main__":
    sys.exit(main())
