#!/usr/bin/env bash
# Makes the zip to upload as a Gradescope "Autograder (programming assignment)" configuration:
#   setup.sh, run_autograder        at the top, as Gradescope wants them
#   rubric.toml                     with --rubric FILE: the rubric run_autograder grades with
#   shader-grader/                  this repository (no build folders, no .git), which setup.sh builds
# Gradescope unpacks the zip into /autograder/source.
#
#   integrations/gradescope/make-autograder-zip.sh [--rubric rubrics/lab-3.1-lambert.toml] autograder.zip
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
rubric=""
if [ "${1:-}" = "--rubric" ]; then
  rubric="$2"
  shift 2
fi
out="${1:?usage: make-autograder-zip.sh [--rubric FILE] OUT.zip}"
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac

staging="$(mktemp -d)"
trap 'rm -rf "$staging"' EXIT
cp "$here/setup.sh" "$here/run_autograder" "$staging/"
[ -z "$rubric" ] || cp "$rubric" "$staging/rubric.toml"
mkdir "$staging/shader-grader"
tar -C "$repo" --exclude=./build --exclude=./.git --exclude='./grader-results*' -cf - . | tar -C "$staging/shader-grader" -xf -

python3 - "$staging" "$out" <<'PY'
import os, sys, zipfile
staging, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    for folder, dirs, files in os.walk(staging):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(folder, name)
            info = zipfile.ZipInfo.from_file(path, os.path.relpath(path, staging))
            with open(path, "rb") as f:
                z.writestr(info, f.read(), zipfile.ZIP_DEFLATED)
PY
echo "make-autograder-zip: wrote $out"
