"""A finished run's files as Python objects (docs/results.md describes them).

    run = tadell.results.load("results/sm")
    run.tables["curves"]      # curves.csv as a pandas DataFrame
    run.summary, run.config   # summary.json and config.yaml as dicts
    run.meta                  # meta.json
    run.models["tadell_trial0"]  # models/tadell_trial0.json

Numbers are read back exactly (pandas' round_trip float parser): a value
equals the double the CLI computed, bit for bit.
"""

import json
import os

__all__ = ["Run", "load"]


class Run:
    """The tables, summary, config, meta and models of one run directory."""

    def __init__(self, path):
        self.path = os.fspath(path)
        if not os.path.isdir(self.path):
            raise ValueError(f"run: {self.path} is not a directory")
        if not os.path.exists(os.path.join(self.path, "config.yaml")):
            raise ValueError(f"run: {self.path} has no config.yaml (not a tadell run)")
        self._tables = None
        self._models = None

    def _file(self, name):
        return os.path.join(self.path, name)

    @property
    def tables(self):
        """{name: DataFrame} of every <name>.csv of the run."""
        if self._tables is None:
            import pandas as pd
            self._tables = {}
            for name in sorted(os.listdir(self.path)):
                if name.endswith(".csv"):
                    self._tables[name[:-4]] = pd.read_csv(self._file(name),
                                                          float_precision="round_trip")
        return self._tables

    def _json(self, name):
        path = self._file(name)
        if not os.path.exists(path):
            return None
        with open(path, encoding="utf-8") as f:
            return json.load(f)

    @property
    def summary(self):
        """summary.json as a dict (None for an unfinished run)."""
        return self._json("summary.json")

    @property
    def meta(self):
        return self._json("meta.json")

    @property
    def config(self):
        """The resolved config.yaml (every key, defaults included) as a dict."""
        from ._tadell import load_yaml
        return load_yaml(self._file("config.yaml"))

    @property
    def models(self):
        """{name: dict} of models/<name>.json (the saved bases, codes and policies)."""
        if self._models is None:
            self._models = {}
            folder = self._file("models")
            if os.path.isdir(folder):
                for name in sorted(os.listdir(folder)):
                    if name.endswith(".json"):
                        self._models[name[:-5]] = self._json(os.path.join("models", name))
        return self._models

    def __repr__(self):
        return f"tadell.results.Run({self.path!r})"


def load(run):
    """The run in directory `run` (e.g. results/sm)."""
    return Run(run)
