#!/usr/bin/python3
"""Accuracy of the main job over the whole slide against a reference run: the command line of
tribo_sph.main_job (python/tribo_sph; build/env.sh puts it on PYTHONPATH).

    main_job_accuracy.py OUT.md REF_DIR NAME=RUN_DIR ...
"""
import sys

from tribo_sph.main_job import accuracy_table

if __name__ == "__main__":
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    accuracy_table(sys.argv[1], sys.argv[2], sys.argv[3:])
