#pragma once
// The binding stress set (tests/binding-stress/README.md): lab-3.1 vertex shaders in the styles real students
// write, each labelled correct or faulty in expected.tsv, and, in programs.tsv, what a correct Qt program of the
// lab would send it (which attribute and uniform gets which value). Shared by stress_test (the real CLI: a correct
// shader gets full marks, a faulty one loses points) and oracle_test (the labels themselves: driven as its
// program drives it, a correct shader matches the CPU reference in every scenario, a faulty one does not).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace grader::stress {

/// One row of expected.tsv, with its program from programs.tsv.
struct StressShader {
  std::string path;      ///< relative to tests/binding-stress/: "correct/01-skeleton-helpers.vert"
  bool correct = true;   ///< expected.tsv's "correct" or "faulty"
  std::string rubric;    ///< as `grader check --rubric` takes it: "builtin:lab-3.1-phong" or "rubrics/x.toml"
  std::string style;     ///< a few words
  std::string mistakes;  ///< faulty ones: the mistake(s); empty for correct ones
  /// expected.tsv's "names-disagree": faulty as its program sends the values (the names say so), but what the
  /// shader does with each variable is a correct shader's: only the program knows which value it sends where.
  /// The grader grades what the shader does (full marks) and warns that the names say otherwise.
  bool namesDisagree = false;
  std::string program;   ///< programs.tsv: what the student's program sends the shader (see README.md)
  /// today.tsv: what the grader gave this shader when the set was written, for a shader that did not yet get
  /// what its label deserves (issue 11 is open); empty when it must already.
  std::string today;
};

/// Test output names a shader by its path.
void PrintTo(const StressShader& shader, std::ostream* out);

/// The folder of the set: <source>/tests/binding-stress.
std::filesystem::path stressFolder();

/// Every row of expected.tsv in file order, each with its program and today.tsv's note (the file may be absent).
/// Throws std::runtime_error naming the file
/// and line when a row is malformed, a shader file is missing, a row has no program or a shader file of the
/// set has no row: a broken table stops the test executables (their test discovery fails at build time), it
/// never shrinks the set.
std::vector<StressShader> stressShaders();

/// A gtest-safe name for a row: "correct_01_skeleton_helpers".
std::string testNameOf(const StressShader& shader);

/// The file's bytes.
std::string readFile(const std::filesystem::path& file);

}  // namespace grader::stress
