# GitHub Actions workflow for a course repository (or each student's repository): on every push it builds
# the shader grader and grades the student's vertex shader with `grader check`. The student sees
#  - annotations on the shader's lines (compile errors, the diagnosed mistake with its fix) in the run and
#    on the commit,
#  - a summary of the run (verdict, score, a table of criteria, the diagnosis), and
#  - the JUnit XML (grader-junit.xml, one test per rubric criterion) as an artifact, for test reporters.
# The job fails unless every criterion passes (grader exit codes: 0 passed, 1 failed criteria, 2 could not
# grade, 3 bad rubric or options).
#
# Copy this file to .github/workflows/grade-shader.yml in the course repository and set GRADER_REPOSITORY
# (and GRADER_REF to pin a version). SUBMISSION is what is graded: the repository's root (the grader finds
# the shader: shaders/basicLlumShader.vert in the Qt project, else any .vert), or a path to the .vert file.
name: grade-shader

on:
  push:
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

env:
  GRADER_REPOSITORY: https://github.com/your-course/shader-grader.git
  GRADER_REF: main
  SUBMISSION: .
  # A rubric of the grader's repository (rubrics/...), a file of this repository, or builtin:ID.
  RUBRIC: builtin:lab-3.1-phong

jobs:
  grade:
    runs-on: ubuntu-latest
    # The grader is built and tested on Debian 12: its packages, under their Debian names.
    container: debian:12
    timeout-minutes: 30
    steps:
      - name: Install the grader's packages
        run: |
          apt-get update -q
          DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
            ca-certificates git build-essential cmake ninja-build pkg-config \
            libosmesa6-dev libgl-dev glslang-dev glslang-tools libglm-dev libopenimageio-dev \
            libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfmt-dev libarchive-dev libxxhash-dev

      - name: Check out the student's work
        uses: actions/checkout@v4

      # Outside the workspace: the grader's own sample shaders must not be found as the student's.
      - name: Check out the grader
        run: |
          git clone --depth 1 --branch "$GRADER_REF" "$GRADER_REPOSITORY" "$RUNNER_TEMP/shader-grader"
          echo "GRADER_COMMIT=$(git -C "$RUNNER_TEMP/shader-grader" rev-parse HEAD)" >> "$GITHUB_ENV"

      - name: Cache the grader's build
        uses: actions/cache@v4
        with:
          path: ${{ runner.temp }}/shader-grader-build
          key: shader-grader-debian12-${{ env.GRADER_COMMIT }}

      - name: Build the grader
        run: |
          cmake -S "$RUNNER_TEMP/shader-grader" -B "$RUNNER_TEMP/shader-grader-build" -G Ninja \
            -DCMAKE_BUILD_TYPE=Release -DGRADER_BUILD_TESTS=OFF -DGRADER_BUILD_BENCH=OFF
          cmake --build "$RUNNER_TEMP/shader-grader-build" --target grader grader-worker
          echo "GRADER=$RUNNER_TEMP/shader-grader-build/grader/app/grader" >> "$GITHUB_ENV"

      # Annotations name the shader by its path in this repository (the grader runs at the repository's
      # root); the Markdown summary goes to $GITHUB_STEP_SUMMARY, which the grader reads.
      - name: Grade the shader
        run: |
          rubric="$RUBRIC"
          case "$rubric" in
            builtin:*) ;;
            rubrics/*) [ -f "$rubric" ] || rubric="$RUNNER_TEMP/shader-grader/$rubric" ;;
          esac
          "$GRADER" check "$SUBMISSION" --rubric "$rubric" --format github --format junit=grader-junit.xml

      - name: Upload the JUnit report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: grader-junit
          path: grader-junit.xml
          if-no-files-found: warn
