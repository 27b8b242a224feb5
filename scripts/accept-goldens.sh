#!/usr/bin/env bash
# Accepts golden-image candidates after a human looked at them: copies each
# <test-output>/<name>.actual.png (written by a failing or new golden test) to
# tests/golden/<name>.png, and creates tests/golden/<name>.json with the default limits if the
# golden has no sidecar yet. Prints every file it copied.
#
#   scripts/accept-goldens.sh <test-output-dir> [name ...]
#
# With names, only those goldens are accepted (e.g. "renderer/mip_bonsai").
set -euo pipefail

if [[ $# -lt 1 || "$1" == "-h" || "$1" == "--help" ]]; then
  echo "usage: $0 <test-output-dir> [name ...]   (e.g. $0 build/dev/test-output)" >&2
  exit 2
fi
src="${1%/}"
shift
if [[ ! -d "$src" ]]; then
  echo "error: $src is not a directory" >&2
  exit 2
fi
golden="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/golden"

copied=0
while IFS= read -r -d '' actual; do
  rel="${actual#"$src"/}"
  name="${rel%.actual.png}"
  if [[ $# -gt 0 ]]; then
    wanted=0
    for n in "$@"; do [[ "$n" == "$name" ]] && wanted=1; done
    [[ $wanted -eq 1 ]] || continue
  fi
  mkdir -p "$(dirname "$golden/$name.png")"
  cp "$actual" "$golden/$name.png"
  echo "copied $actual -> tests/golden/$name.png"
  if [[ ! -f "$golden/$name.json" ]]; then
    printf '{\n  "max_channel_diff": 2,\n  "max_fraction_over": 0.001\n}\n' > "$golden/$name.json"
    echo "created tests/golden/$name.json (default limits)"
  fi
  copied=$((copied + 1))
done < <(find "$src" -name '*.actual.png' -type f -print0 | sort -z)

if [[ $copied -eq 0 ]]; then
  echo "no *.actual.png found under $src${1:+ matching the given names}" >&2
  exit 1
fi
echo "$copied golden(s) accepted; review with git diff tests/golden before committing"
