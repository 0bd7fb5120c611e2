#!/usr/bin/env bash
# No-behaviour-change check for refactors: the outputs of this checkout against another
# revision's (default HEAD~1), byte for byte: the JSON of every bundled trial file, the JSON of
# `check trials/fleet/`, the Markdown of `check trials/vessels/`, the manual page, the help
# and a completion script. Exits 1 and shows the first differences when anything moved.
#
#   bash tests/same_outputs.sh [REV]
set -euo pipefail
cd "$(dirname "$0")/.."
rev="${1:-HEAD~1}"
work="$(mktemp -d)"
trap 'git worktree remove --force "$work/old" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git worktree add --detach -q "$work/old" "$rev"
(cd "$work/old" && CARGO_TARGET_DIR="$work/old-target" cargo build --release -q)
cargo build --release -q
outputs() { # binary, folder
  local b="$1" o="$2"
  mkdir -p "$o"
  for t in trials/*.toml; do "$b" run "$t" --format json --no-tracks >"$o/$(basename "$t").json" 2>/dev/null || true; done
  "$b" check trials/fleet/ --format json >"$o/fleet.json" 2>/dev/null || true
  "$b" check trials/vessels/ --format markdown >"$o/vessels.md" 2>/dev/null || true
  "$b" man >"$o/man.roff"
  "$b" --help >"$o/help.txt"
  "$b" completions bash >"$o/completions.bash"
}
outputs "$work/old-target/release/seatrial" "$work/before"
outputs "$(pwd)/target/release/seatrial" "$work/after"
if diff -r "$work/before" "$work/after" >"$work/diff"; then
  echo "identical: $(ls "$work/after" | wc -l) outputs against $rev"
else
  head -40 "$work/diff"
  exit 1
fi
