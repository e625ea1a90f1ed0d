#!/usr/bin/env python3
"""The claim table of docs/reproduction.md, from a reproduction's summaries.

For every claim of SPEC section 6 it prints the numbers the report shows,
taken from RESULTS_DIR/<domain>/summary.json (across-trial mean ± standard
error, ddof = 1, of per-trial task means; paired sign-flip tests across
trials) and RESULTS_DIR/runtime/meta.json (the runtime summary). The few
statistics summary.json lacks (listed in
tadell_results.claims.statistics_summary_lacks) come from the CSVs.

  claims.py RESULTS_DIR              print the markdown table
  claims.py RESULTS_DIR --check DOC  exit 1 unless DOC contains the table
                                     between <!-- claims:begin --> and
                                     <!-- claims:end --> exactly

Pure Python 3 standard library (runs with any python3).
"""
import argparse
import sys

from tadell_results import claims


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--check", metavar="DOC")
    args = ap.parse_args()
    if not args.check:
        sys.stdout.write(claims.table(args.results))
        return 0
    ok, message = claims.check(args.results, args.check)
    print(message)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
