#pragma once
/// When no fault of the error model explains the colour: which term is wrong, how its mistake looks, and in
/// which scenarios, instead of a bare "unexplained". Built from the per-term split (terms.h): each wrong term's
/// own outputs against the reference's, fitted as a scale (a term twice as strong), as a highlight's width, and
/// as a diffuse fall-off. Never names a fault.

#include <optional>
#include <string>
#include <vector>

#include "grader/core/scenario.h"
#include "grader/core/vertex_outputs.h"
#include "grader/diagnose/catalogue.h"
#include "grader/model/lighting_model.h"
#include "grader/scene/harness_scene.h"

namespace grader::diagnose {

struct TermCheck;

struct TermMismatch {
  std::string term;         ///< "ambient", "diffuse", "specular"
  double shareWithin = 0;   ///< of the vertices, where the term agrees with the reference
  /// The student's term as a multiple of the reference's (least squares over the lit vertices), and whether that
  /// scale explains the term (what is left is under a tenth of the term).
  double strength = 1.0;
  bool isScale = false;
  /// Specular: the highlight's area (vertices above a twentieth of its peak), the student's over the reference's;
  /// 0 when there is no highlight to measure.
  double width = 0.0;
  /// Diffuse: the strength on the vertices the light grazes over the strength where it hits straight (1: the
  /// same fall-off as the reference; under 1 it fades faster towards the edge of the lit side).
  double falloff = 1.0;
};

struct Localisation {
  std::vector<TermMismatch> terms;     ///< the wrong terms, in the order ambient, diffuse, specular
  std::vector<std::string> scenarios;  ///< ids of the scenarios whose colours do not match
  std::size_t scenariosChecked = 0;    ///< of how many
};

/// The localisation of a colour no fault explains; nullopt when the terms cannot be split (their scenarios are
/// missing, or the light colour is a constant of the shader) or none of them is wrong.
std::optional<Localisation> localise(const scene::HarnessScene& scene, const std::vector<Scenario>& scenarios,
                                     const std::vector<VertexOutputs>& student, const model::ReferenceSettings& correct,
                                     const std::vector<TermCheck>& terms,
                                     std::vector<std::string> mismatchingScenarios);

/// One paragraph for the student: "Your specular term is about twice as strong as expected. It shows in the
/// scenarios base, camera-orbit."
std::string describe(const Localisation& localisation, Language language);

}  // namespace grader::diagnose
