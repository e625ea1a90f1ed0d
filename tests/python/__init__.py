"""Tests of scripts/ (the tadell_results package and its CLIs); unittest only.

From the repository root:

    /usr/bin/python3 -m unittest discover -s tests/python -t .

Tests that need a smoke run read its directory from TADELL_SMOKE_DIR
(`tadell run configs/smoke.yaml --out DIR`) and are skipped when it is
unset; the figure tests are skipped where numpy or matplotlib is missing.
"""
