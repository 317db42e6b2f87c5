#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image (Ubuntu 22.04 by default). It
# installs nothing from the image's packages and builds nothing: it unpacks the portable bundle that the
# autograder zip carries (shader-grader.tar.gz, made by scripts/make-bundle.sh, see make-autograder-zip.sh),
# which holds the grader, its worker and every library they load, and links `grader` and `grader-worker`
# into /usr/local/bin, where run_autograder looks for them.
#
# Environment (for testing outside Gradescope):
#   AUTOGRADER_ROOT  the autograder folder (default /autograder)
#   GRADER_BUNDLE    the bundle (default $AUTOGRADER_ROOT/source/shader-grader.tar.gz)
#   GRADER_PREFIX    where it goes: PREFIX/shader-grader/ and the links in PREFIX/bin (default /usr/local)
set -euo pipefail

root="${AUTOGRADER_ROOT:-/autograder}"
bundle="${GRADER_BUNDLE:-$root/source/shader-grader.tar.gz}"
prefix="${GRADER_PREFIX:-/usr/local}"

if [ ! -f "$bundle" ]; then
  echo "setup.sh: no grader bundle at $bundle: make the autograder zip with make-autograder-zip.sh" >&2
  exit 1
fi
mkdir -p "$prefix/bin"
rm -rf "$prefix/shader-grader"
tar -C "$prefix" -xzf "$bundle"
ln -sf "$prefix/shader-grader/bin/grader" "$prefix/bin/grader"
ln -sf "$prefix/shader-grader/bin/grader-worker" "$prefix/bin/grader-worker"

# Unpacking the zip may lose the executable bit; Gradescope copies run_autograder from here.
[ ! -f "$root/source/run_autograder" ] || chmod +x "$root/source/run_autograder" || true

# A smoke test: the grader starts from the bundle and knows its catalogue.
"$prefix/bin/grader" explain >/dev/null
echo "setup.sh: grader unpacked into $prefix/shader-grader ($(cat "$prefix/shader-grader/VERSION" | head -1))"
