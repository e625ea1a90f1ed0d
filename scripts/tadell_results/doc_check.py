"""The engine of scripts/check_doc_numbers.py: a reader of the committed
runs, the two kinds of entries (Quote, Table) and the check of a doc
against them. scripts/check_doc_numbers.py lists the entries and says how
to add one.

Pure Python 3 standard library.
"""
from __future__ import annotations

import csv
import gzip
import io
import json
import os
import re
import subprocess
from dataclasses import dataclass
from typing import Callable, List, Optional

class Results:
    """Cached readers of the committed runs, by path under results/."""

    def __init__(self, root: str):
        self.root = root
        self._json = {}
        self._rows = {}

    def path(self, rel: str) -> str:
        return os.path.join(self.root, "results", rel)

    def json(self, rel: str) -> dict:
        if rel not in self._json:
            with open(self.path(rel)) as f:
                self._json[rel] = json.load(f)
        return self._json[rel]

    def summary(self, run: str) -> dict:
        return self.json(run + "/summary.json")

    def rows(self, run: str, name: str) -> list:
        """The rows of RUN/NAME.csv (or .csv.gz)."""
        key = (run, name)
        if key not in self._rows:
            p = self.path("%s/%s.csv" % (run, name))
            f = open(p, newline="") if os.path.exists(p) else io.TextIOWrapper(gzip.open(p + ".gz"), newline="")
            with f:
                self._rows[key] = list(csv.DictReader(f))
        return self._rows[key]

    def cell(self, run: str, where: str) -> dict:
        """A cell of summary.json by its dotted path, e.g. phases.learning.pg.first."""
        x = self.summary(run)
        for part in where.split("."):
            x = x[part]
        return x

    def comparison(self, run: str, phase: str, statistic: str, a: str, b: str,
                   lists=("comparisons", "zero_shot_vs_trained", "study_comparisons")) -> dict:
        """The paired test of a - b (mean, se, sign_flip_p, wins, losses), either stored order."""
        s = self.summary(run)
        for name in lists:
            for c in s.get(name, []):
                if c["phase"] == phase and c["statistic"] == statistic:
                    if (c["a"], c["b"]) == (a, b):
                        return c
                    if (c["a"], c["b"]) == (b, a):
                        return dict(c, mean=-c["mean"], wins=c["losses"], losses=c["wins"], a=a, b=b)
        raise KeyError("%s: no comparison %s %s %s - %s" % (run, phase, statistic, a, b))

    def improvement(self, run: str, phase: str, a: str, b: str) -> dict:
        for e in self.summary(run)["probability_of_improvement"]:
            if (e["phase"], e["a"], e["b"]) == (phase, a, b):
                return e
        raise KeyError("%s: no P(%s > %s) in %s" % (run, a, b, phase))


# --- formatting ---------------------------------------------------------------

def f3(x: float) -> str:
    return "%.3f" % x


def pm(c: dict, digits: int = 3) -> str:
    return "%.*f ± %.*f" % (digits, c["mean"], digits, c["se"])


def spm(c: dict) -> str:
    """A paired difference: signed mean ± s.e."""
    return "%+.3f ± %.3f" % (c["mean"], c["se"])


def pct(x: float) -> str:
    return "0%" if x == 0 else "%.1f%%" % (100 * x)


def interval(e: dict, key: str = "ci") -> str:
    return "[%.3f, %.3f]" % tuple(e[key])


@dataclass
class Quote:
    doc: str
    pattern: str
    compute: Callable[[Results], List[str]]


@dataclass
class Table:
    doc: str
    header: str
    compute: Callable[[Results], List[str]]
    nth: int = 0  # which of the `of` tables with this header line
    of: int = 1


def after(text: str, label: str, n: int = 1) -> List[str]:
    """The n numbers that follow LABEL in TEXT (a mean, then s.e. or p, ...)."""
    i = text.index(label) + len(label)
    return re.findall(r"[-+]?\d+\.\d+(?:e[-+]\d+)?|< 0\.001", text[i:])[:n]


def p2(x: str) -> str:
    """A table's p (p = 0.2190 style, or < 0.001) as the prose rounds it: two decimals."""
    return x if x.startswith("<") else "%.2f" % float(x)


def table_lines(text: str, header: str, nth: int = 0, of: int = 1) -> List[str]:
    """The lines of the nth of the `of` tables whose header line is HEADER."""
    lines = text.split("\n")
    starts = [i for i, line in enumerate(lines) if line == header]
    if len(starts) != of:
        raise LookupError("%d tables with the header %r, expected %d" % (len(starts), header[:60], of))
    out = []
    for line in lines[starts[nth]:]:
        if not line.startswith("|"):
            break
        out.append(line)
    return out


def spaced(pattern: str) -> str:
    """Every literal space of PATTERN matches any run of white space (a quote may wrap)."""
    return re.sub(r"(?<!\\) ", r"\\s+", pattern)


def _computed(entry, r: Results, what: str) -> Optional[List[str]]:
    """entry.compute(r), or None (and a line saying why) when the files cannot give it."""
    try:
        return entry.compute(r)
    except (LookupError, OSError, ValueError, AttributeError, subprocess.CalledProcessError) as e:
        print("%s: %s: cannot compute it from the files: %s" % (entry.doc, what, e))
        return None


def check(r: Results, docs: List[str], show: bool, TABLES: List["Table"], QUOTES: List["Quote"]) -> int:
    """Check DOCS against the entries (print what they compute, with show); 1 on any mismatch."""
    texts = {}
    for d in docs:
        with open(os.path.join(r.root, d)) as f:
            texts[d] = f.read()
    failures = checked = 0
    for t in TABLES:
        if t.doc not in texts:
            continue
        want = _computed(t, r, "table %r" % t.header[:40])
        if want is None:
            failures += 1
            continue
        if show:
            print("%s, table %s:\n%s\n" % (t.doc, t.header[:50], "\n".join(want)))
            continue
        try:
            got = table_lines(texts[t.doc], t.header, t.nth, t.of)
        except LookupError as e:
            print("%s: %s" % (t.doc, e))
            failures += 1
            continue
        checked += sum(len(re.findall(r"-?\d+\.?\d*", line)) for line in want)
        for k in range(max(len(got), len(want))):
            g = got[k] if k < len(got) else "(missing)"
            w = want[k] if k < len(want) else "(none)"
            if g != w:
                print("%s: table %r, line %d:\n  doc:   %s\n  files: %s" % (t.doc, t.header[:40], k + 1, g, w))
                failures += 1
    for q in QUOTES:
        if q.doc not in texts:
            continue
        want = _computed(q, r, repr(q.pattern[:60]))
        if want is None:
            failures += 1
            continue
        if show:
            print("%s: %s -> %s" % (q.doc, q.pattern[:60], ", ".join(want)))
            continue
        found = list(re.finditer(spaced(q.pattern), texts[q.doc], re.S))
        if len(found) != 1:
            print("%s: %d matches (expected 1) of %r: edit the entry with the sentence" % (q.doc, len(found), q.pattern))
            failures += 1
            continue
        got = list(found[0].groups())
        checked += len(want)
        if got != want:
            print("%s: %r\n  doc:   %s\n  files: %s" % (q.doc, q.pattern[:70], ", ".join(got), ", ".join(want)))
            failures += 1
    if not show:
        print("check_doc_numbers: %s: %d numbers in %d tables and %d quotes, %d mismatches" % (
            ", ".join(docs), checked, sum(t.doc in texts for t in TABLES), sum(q.doc in texts for q in QUOTES),
            failures))
    return 1 if failures else 0
