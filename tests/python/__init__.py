"""Tests of scripts/ (the tadell_results package and its CLIs); unittest only.

From the repository root:

    /usr/bin/python3 -m unittest discover -s tests/python -t .

Tests that need a smoke run read its directory from TADELL_SMOKE_DIR
(`tadell run configs/smoke.yaml --out DIR`) and are skipped when it is
unset; the figure tests are skipped where numpy or matplotlib is missing.
The claim-table tests read the reproduction from TADELL_PAPER_DIR (default
results/paper) and are skipped, saying why, while its summary.json files
predate the auc cells, per-trial values, zero_shot_vs_trained and
study_comparisons.
"""
