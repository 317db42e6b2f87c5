#!/usr/bin/env bash
# The portable bundle (scripts/make-bundle.sh) runs with nothing but itself: it is unpacked into an empty root
# that holds only the bundle, /proc, /dev and the submissions, and `grader check` and `grader grade` run
# there through chroot in a private mount namespace (as root: unshare --mount; else a user namespace).
#
#   tests/bundle/bundle_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail

source_dir="$1"
build_dir="$2"
work="$(mktemp -d /tmp/grader-bundle-XXXXXX)"
trap 'rm -rf "$work"' EXIT
start=$SECONDS

"$source_dir/scripts/make-bundle.sh" --build-dir "$build_dir" "$work/shader-grader.tar.gz"
echo "bundle: $(du -h "$work/shader-grader.tar.gz" | cut -f1) compressed, packed in $((SECONDS - start)) s"

root="$work/root"
mkdir -p "$root/proc" "$root/dev" "$root/in/class"
tar -C "$root" -xzf "$work/shader-grader.tar.gz"
samples="$source_dir/submissions-sample"
cp -r "$samples/alba-phong-skeleton" "$root/in/alba"
cp -r "$samples/gina-l-not-normalised" "$root/in/gina"
# A class as Moodle downloads it, one student handing in a zip: the intake needs libarchive, the C.UTF-8
# locale and iconv from the bundle.
cp -r "$samples/alba-phong-skeleton" "$root/in/class/Anna Puig_12345_assignsubmission_file_"
mkdir -p "$root/in/class/Bernat Vidal_12346_assignsubmission_file_"
(cd "$samples/gina-l-not-normalised" && tar -cf - . ) | (cd "$root/in" && mkdir gina-tree && tar -C gina-tree -xf -)
(cd "$root/in/gina-tree" && "$root/shader-grader/bin/grader" --help >/dev/null)  # the bundle runs outside too
python3 - "$root/in/gina-tree" "$root/in/class/Bernat Vidal_12346_assignsubmission_file_/lab3.zip" <<'PY'
import os, sys, zipfile
source, target = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(target, "w") as z:
    for folder, _, files in os.walk(source):
        for name in files:
            path = os.path.join(folder, name)
            z.write(path, os.path.relpath(path, source))
PY
rm -rf "$root/in/gina-tree"

echo "the root holds: $(cd "$root" && ls | tr '\n' ' ')"
[ "$(cd "$root" && ls | tr '\n' ' ')" = "dev in proc shader-grader " ] || { echo "FAIL: unexpected files in the root"; exit 1; }

# Runs COMMAND... inside the root, /proc and /dev bound in, in a mount namespace of its own.
in_root() {
  local script='mount --rbind /proc "$0/proc" && mount --rbind /dev "$0/dev" && exec chroot "$0" "$@"'
  if [ "$(id -u)" -eq 0 ]; then
    unshare --mount --propagation private -- sh -c "$script" "$root" "$@"
  else
    unshare --user --map-root-user --mount --propagation private -- sh -c "$script" "$root" "$@"
  fi
}

export MESA_SHADER_CACHE_DISABLE=true
failed=0
expect() {  # expect WHAT TEXT FILE
  if grep -qF -- "$2" "$3"; then echo "ok: $1"; else echo "FAIL: $1: no '$2' in:"; cat "$3"; failed=1; fi
}

set +e
in_root /shader-grader/bin/grader check /in/alba --format json >"$work/alba.json" 2>"$work/alba.err"
alba=$?
in_root /shader-grader/bin/grader check /in/gina --format text --format html=/in/gina.html >"$work/gina.txt" 2>"$work/gina.err"
gina=$?
in_root /shader-grader/bin/grader grade /in/class --out /in/out -q --no-html >"$work/class.txt" 2>"$work/class.err"
class=$?
set -e
cat "$work/alba.err" "$work/gina.err" "$work/class.err"
[ "$alba" -eq 0 ] || { echo "FAIL: check of a correct shader exited $alba"; failed=1; }
expect "a correct shader passes in the root" '"verdict": "passed"' "$work/alba.json"
expect "with full marks" '"points": 10.0' "$work/alba.json"
[ "$gina" -eq 1 ] || { echo "FAIL: check of a faulty shader exited $gina"; failed=1; }
expect "a faulty shader's mistake is named" "L is not normalised [l-not-normalised]" "$work/gina.txt"
expect "its report.html has the pictures the bundled module draws" '<img src="data:image/png;base64,' "$root/in/gina.html"
[ "$class" -eq 0 ] || { echo "FAIL: grade of the class exited $class"; cat "$work/class.txt"; failed=1; }
expect "the class is graded, the zip taken in" "12346                                    failed              4/10" "$work/class.txt"
expect "its gradebook is written" '"Participant 12345","Anna Puig",10.00' "$root/in/out/gradebook.csv"
# Gradescope: the autograder zip holds the bundle; setup.sh only unpacks it, run_autograder grades with it.
autograder="$work/autograder"
mkdir -p "$autograder/submission"
"$source_dir/integrations/gradescope/make-autograder-zip.sh" --bundle "$work/shader-grader.tar.gz" "$work/autograder.zip"
python3 -c "import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" "$work/autograder.zip" "$autograder/source"
AUTOGRADER_ROOT="$autograder" GRADER_PREFIX="$work/prefix" bash "$autograder/source/setup.sh" >"$work/setup.log" 2>&1 ||
  { echo "FAIL: setup.sh"; cat "$work/setup.log"; failed=1; }
cp -r "$samples/gina-l-not-normalised/." "$autograder/submission/"
AUTOGRADER_ROOT="$autograder" GRADER="$work/prefix/bin/grader" GRADER_RUBRIC= GRADER_ARGS= \
  bash "$autograder/source/run_autograder" >"$work/run.log" 2>&1 || { echo "FAIL: run_autograder"; failed=1; }
expect "Gradescope's results come from the unpacked bundle" '"score": 4.0' "$autograder/results/results.json"
expect "and name the mistake" "[l-not-normalised]" "$autograder/results/results.json"
echo "bundle test: $((SECONDS - start)) s in all"
exit "$failed"
