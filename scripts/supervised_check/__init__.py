"""Helpers of scripts/check_supervised.py: an independent NumPy and
scikit-learn re-computation of a supervised tadell run (docs/supervised.md,
"Checks").

  data       the CSV data, read raw from the config's column names
  protocol   the protocol of docs/supervised_method.md, sections 0-3: the
             preprocessing (Eqs. P1-P4), the base learners with their
             penalty mask, the zero-shot baselines, the closed-form bases,
             the LASSO and the metrics
  fit        one fit of a trial (the learning and zero-shot fit, each n of
             sample_efficiency, each count of tasks_seen) from the raw data
  baselines  the zero-shot baselines again, by scikit-learn pipelines from
             the raw data, and the sanity rule (a model of the training
             tasks against the constant model)
  sanity     that rule on the run's scores, summary.json and the baselines
"""
