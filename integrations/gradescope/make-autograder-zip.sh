#!/usr/bin/env bash
# Makes the zip to upload as a Gradescope "Autograder (programming assignment)" configuration:
#   setup.sh, run_autograder        at the top, as Gradescope wants them
#   rubric.toml                     with --rubric FILE: the rubric run_autograder grades with
#   shader-grader.tar.gz            the portable bundle (scripts/make-bundle.sh), which setup.sh unpacks:
#                                   nothing is built or installed on Gradescope's image
# Gradescope unpacks the zip into /autograder/source.
#
#   integrations/gradescope/make-autograder-zip.sh [--rubric FILE] [--bundle BUNDLE.tar.gz] autograder.zip
#
# Without --bundle the bundle is made from build/default (configured and built first when needed).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
rubric=""
bundle=""
while [ $# -gt 1 ]; do
  case "$1" in
    --rubric) rubric="$2"; shift 2 ;;
    --bundle) bundle="$2"; shift 2 ;;
    *) break ;;
  esac
done
out="${1:?usage: make-autograder-zip.sh [--rubric FILE] [--bundle BUNDLE.tar.gz] OUT.zip}"
case "$out" in /*) ;; *) out="$PWD/$out" ;; esac

staging="$(mktemp -d)"
trap 'rm -rf "$staging"' EXIT
cp "$here/setup.sh" "$here/run_autograder" "$staging/"
[ -z "$rubric" ] || cp "$rubric" "$staging/rubric.toml"
if [ -n "$bundle" ]; then
  cp "$bundle" "$staging/shader-grader.tar.gz"
else
  "$repo/scripts/make-bundle.sh" "$staging/shader-grader.tar.gz"
fi

python3 - "$staging" "$out" <<'PY'
import os, sys, zipfile
staging, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    for folder, dirs, files in os.walk(staging):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(folder, name)
            info = zipfile.ZipInfo.from_file(path, os.path.relpath(path, staging))
            # The bundle is compressed already: stored as it is.
            method = zipfile.ZIP_STORED if name.endswith(".tar.gz") else zipfile.ZIP_DEFLATED
            info.compress_type = method
            with open(path, "rb") as f:
                z.writestr(info, f.read(), method)
PY
echo "make-autograder-zip: wrote $out ($(du -h "$out" | cut -f1))"
