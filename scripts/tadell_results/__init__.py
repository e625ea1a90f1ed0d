"""Reading and presenting the results directories that `tadell run` writes.

  io       the one reader of a run directory: its CSVs (X.csv or X.csv.gz),
           summary.json, meta.json, and typed views of summary.json's cells
  figures  the figures of scripts/plot.py (needs numpy and matplotlib)
  claims   the claim table of docs/reproduction.md (scripts/claims.py)

The figures and the claim table take their statistics from summary.json (and
the runtime summary of meta.json), the one place that computes them; nothing
here computes a mean, standard error or paired test. A summary.json that
predates a field asked for raises io.SummaryFieldMissing, naming the field.
scripts/check_summary.py, the independent re-derivation of summary.json,
deliberately does not use this package.

`io` and `claims` are pure standard library; import `figures` only where
numpy and matplotlib are available.
"""
