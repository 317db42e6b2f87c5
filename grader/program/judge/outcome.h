#pragma once
/// What the program path adds to a submission's result besides its criteria: how far it got, its times and
/// the frames the harness grabbed (for the HTML report).

#include <string>
#include <vector>

namespace grader::program {

struct ProgramFrame {
  std::string name;     ///< "initial", "after-minus-x", "after-plus-x", "after-camera"
  std::string caption;  ///< for people: "after K (the light towards -X)"
  std::string png;      ///< the PNG file's bytes
};

struct ProgramOutcome {
  /// "graded", or why the program criteria were not judged: "not-run" (the machine lacks a tool),
  /// "no-project", "build-error", "build-timed-out", "timed-out", "crashed", "no-gl-widget".
  std::string status = "graded";
  std::string reason;          ///< one sentence when not graded
  std::string loadedShader;    ///< the submission's file the program loaded as its vertex shader ("" unknown)
  std::vector<ProgramFrame> frames;
  // What varies from run to run: not part of a result's content.
  double buildSeconds = 0.0;
  double runSeconds = 0.0;
};

}  // namespace grader::program
