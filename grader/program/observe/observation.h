#pragma once
/// The program path's observe stage: what the student's program handed to GL, per draw, as the GL spy logged
/// it (grader/program/harness/gl_spy.cpp), and how far the harness got (its events). Phases follow the
/// harness's marks: the draws after "grab:initial" are the frame grabbed as "initial", and so on.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/result.h"

namespace grader::program {

struct UniformObservation {
  std::string name;
  std::string type;           ///< "vec3", "mat4", ... ("other" for samplers)
  bool set = false;           ///< the program set it with a glUniform* call
  std::vector<double> value;  ///< as GL held it at the draw (column-major for matrices); empty when not read
};

struct AttributeObservation {
  std::string name;
  bool array = false;      ///< per-vertex data from a buffer (else GL's constant generic value)
  bool readable = true;    ///< the spy could read its buffer
  bool more = false;       ///< more distinct values than the spy keeps
  std::vector<std::vector<double>> values;  ///< distinct values over the drawn vertices
  std::vector<std::size_t> counts;          ///< how many vertices had each
};

struct DrawObservation {
  int program = 0;
  std::size_t vertices = 0;
  std::vector<UniformObservation> uniforms;
  std::vector<AttributeObservation> attributes;

  /// The uniform (attribute) with one of `names`: exact first, then ignoring case.
  const UniformObservation* uniform(const std::vector<std::string>& names) const;
  const AttributeObservation* attribute(const std::vector<std::string>& names) const;
};

struct LoadedProgram {
  int id = 0;
  bool linked = false;
  std::string vertexSource;    ///< as the program passed it to glShaderSource (Qt's prefix included)
  std::string fragmentSource;
};

struct Phase {
  std::string mark;  ///< "grab:initial", "key:K", ...
  std::vector<DrawObservation> draws;
};

/// How far the harness got.
struct HarnessEvents {
  bool started = false;       ///< the harness ran (the program's QApplication was made)
  std::vector<std::string> windows;  ///< class names of the windows shown without a GL widget
  bool shown = false;         ///< a window with a GL widget was shown
  bool firstFrame = false;
  bool noFirstFrame = false;  ///< the harness gave up waiting for it
  bool noGlWidget = false;
  bool done = false;           ///< every step of the script ran
  std::string lastStep;        ///< the last key or grab it began ("key:K")
  std::vector<std::string> keysWithoutRepaint;  ///< keys after which the program asked for no repaint
};

struct ProgramObservation {
  std::vector<LoadedProgram> programs;
  std::vector<Phase> phases;  ///< in order; draws before the first mark are in a phase with mark ""
  HarnessEvents events;
  std::size_t drawsDropped = 0;  ///< draws past the spy's limit, not logged

  const Phase* phase(const std::string& mark) const;
};

/// Reads the harness's events and the spy's log. Missing files give an empty observation (the program did
/// not get that far); unreadable lines are skipped. Nothing in them is trusted beyond its shape.
ProgramObservation readObservation(const std::filesystem::path& eventsFile, const std::filesystem::path& spyLog);

/// A shader source as the student wrote it: Qt's prefix (its #define lines and "#line 1") taken off.
std::string withoutQtPrefix(const std::string& source);

}  // namespace grader::program
