#!/usr/bin/env python3
"""The claim table of docs/reproduction.md, from a reproduction's summaries.

For every claim of the paper it prints the numbers the report shows,
taken from RESULTS_DIR/<domain>/summary.json (across-trial mean ± standard
error, ddof = 1, of per-trial task means, the auc cells included; paired
sign-flip tests across trials from `comparisons`, `zero_shot_vs_trained` and
`study_comparisons`) and RESULTS_DIR/runtime/meta.json (the runtime
summary); no statistic is computed from the CSVs. A summary.json written
before it held those fields makes it exit 1, naming the missing field.

  claims.py RESULTS_DIR              print the markdown table
  claims.py RESULTS_DIR --more DIR2  the same, with a last column of the
                                     verdicts of DIR2 (the same protocol with
                                     more trials) and the list of those that change
  claims.py RESULTS_DIR [--more DIR2] --check DOC
                                     exit 1 unless DOC contains that table
                                     between <!-- claims:begin --> and
                                     <!-- claims:end --> exactly

Pure Python 3 standard library (runs with any python3).
"""
import argparse
import os
import sys

from tadell_results import claims
from tadell_results.io import SummaryFieldMissing


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--check", metavar="DOC")
    ap.add_argument("--more", metavar="DIR2")
    args = ap.parse_args()
    for d in [args.results] + ([args.more] if args.more else []):
        if not os.path.isdir(d):
            print("claims.py: %s: no such directory" % d, file=sys.stderr)
            return 2
    try:
        if not args.check:
            sys.stdout.write(claims.table(args.results, args.more))
            return 0
        ok, message = claims.check(args.results, args.check, args.more)
    except SummaryFieldMissing as e:
        print("claims.py: %s" % e, file=sys.stderr)
        return 1
    except (OSError, ValueError, KeyError) as e:  # unreadable or malformed files: one line
        print("claims.py: %s" % e, file=sys.stderr)
        return 1
    print(message)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
