#!/usr/bin/env bash
# Recreates the saved models of a committed supervised run (docs/supervised.md,
# "Checks"), which keeps no models/ (tens of MB), and checks the run with them.
#
#   scripts/recreate_models.sh RUN_DIR [OUT]
#
# Reruns RUN_DIR/config.yaml (the run's own resolved config) with the binary
# ($TADELL, default build/tadell; $THREADS threads, default all cores) from the
# repository root (the config's data paths are relative to it), then requires
# the rerun to equal the run byte for byte: its supervised.csv against
# RUN_DIR/supervised.csv (or the gunzipped RUN_DIR/supervised.csv.gz), its
# summary.json and config.yaml against RUN_DIR's. Then:
#   - without OUT: moves the rerun's models/ into RUN_DIR/models (refused if
#     RUN_DIR/models exists; git ignores it) and runs scripts/check_supervised.py
#     on RUN_DIR;
#   - with OUT (a directory that must not exist yet, or be empty): leaves the
#     whole rerun there and runs scripts/check_supervised.py on OUT.
# Nothing of RUN_DIR is changed but the added models/. Exits non-zero on any
# difference or a failed check; a different tadell version than the one the
# run records (meta.json) is reported first, as the likely cause.
set -euo pipefail

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
case "${1:-}" in -h|--help) usage; exit 0 ;; "") usage >&2; exit 2 ;; esac
[ $# -le 2 ] || { usage >&2; exit 2; }

abspath() { (cd "$(dirname "$1")" && echo "$(pwd -P)/$(basename "$1")"); }
RUN=$(abspath "$1")
OUT=${2:+$(abspath "$2")}
REPO=$(cd "$(dirname "$0")/.." && pwd -P)
if [ -n "${TADELL:-}" ]; then
  case "$TADELL" in /*) ;; */*) TADELL=$(abspath "$TADELL") ;; esac  # else a name on PATH
else
  TADELL=$REPO/build/tadell
fi
THREADS=${THREADS:-$(nproc)}
PYTHON=python3
if [ -x /usr/bin/python3 ]; then PYTHON=/usr/bin/python3; fi
die() { echo "recreate_models.sh: $*" >&2; exit 1; }

for f in config.yaml summary.json meta.json; do
  [ -f "$RUN/$f" ] || die "$RUN/$f: no such file (not a finished run?)"
done
if [ -f "$RUN/supervised.csv" ]; then TABLE=$RUN/supervised.csv
elif [ -f "$RUN/supervised.csv.gz" ]; then TABLE=$RUN/supervised.csv.gz
else die "$RUN has no supervised.csv or supervised.csv.gz (not a supervised run?)"; fi
grep -q '^family: "\{0,1\}supervised' "$RUN/config.yaml" || die "$RUN/config.yaml: not a supervised run"
if [ -n "$OUT" ]; then
  if [ -e "$OUT" ] && [ -n "$(ls -A "$OUT")" ]; then die "$OUT exists and is not empty"; fi
  DEST=$OUT
else
  [ ! -e "$RUN/models" ] || die "$RUN/models exists already (check it with scripts/check_supervised.py)"
  TMP=$(mktemp -d "${TMPDIR:-/tmp}/recreate_models.XXXXXX")
  trap 'rm -rf "$TMP"' EXIT
  DEST=$TMP/run
fi
cd "$REPO"
command -v "$TADELL" >/dev/null || die "$TADELL: no such binary (build it, or set TADELL)"

recorded=$("$PYTHON" -c 'import json,sys; m=json.load(open(sys.argv[1]));
print("%s (git %s)" % (m.get("tadell_version"), m.get("git_revision")))' "$RUN/meta.json")
echo "recreate_models.sh: $RUN was written by tadell $recorded; rerunning with $("$TADELL" --version)"

"$TADELL" run "$RUN/config.yaml" --out "$DEST" --threads "$THREADS" >/dev/null

status=0
same() {  # same LABEL FILE_A FILE_B
  if cmp -s "$2" "$3"; then echo "  $1: identical"
  else echo "  $1: DIFFERS ($(cmp "$2" "$3" 2>&1 | head -1))"; status=1; fi
}
case "$TABLE" in
  *.gz) gunzip -c "$TABLE" > "$DEST/.committed_supervised.csv"
        same "supervised.csv (against the gunzipped one)" "$DEST/.committed_supervised.csv" \
          "$DEST/supervised.csv"
        rm -f "$DEST/.committed_supervised.csv" ;;
  *) same supervised.csv "$TABLE" "$DEST/supervised.csv" ;;
esac
same summary.json "$RUN/summary.json" "$DEST/summary.json"
same config.yaml "$RUN/config.yaml" "$DEST/config.yaml"
if [ "$status" -ne 0 ]; then
  echo "recreate_models.sh: the rerun differs from $RUN: its models are not the run's" >&2
  [ -n "$OUT" ] && echo "recreate_models.sh: the rerun is left in $OUT" >&2
  exit 1
fi
if [ -n "$OUT" ]; then
  CHECK=$OUT
else
  mv "$DEST/models" "$RUN/models"
  CHECK=$RUN
fi
echo "recreate_models.sh: the rerun equals the run byte for byte; models in $CHECK/models"
"$PYTHON" scripts/check_supervised.py "$CHECK"
