#pragma once
/// Source pointers: the line of the student's shader behind a diagnosed fault, found from the AST's facts
/// (uses, calls, assignments) and the binding's names (which variable is the normal, the light, ...).

#include <optional>

#include "grader/bind/binding.h"
#include "grader/core/source_facts.h"
#include "grader/model/faults.h"

namespace grader::diagnose {

/// The line to look at for `fault`, or nullopt when the AST gives none (a fault can be the absence of code
/// that has no place, e.g. a missing term in a shader with no output assignment).
/// Examples: a normal-matrix fault points at the statement that builds the normal matrix (or, without one,
/// where the normal is used); a light-space fault where the light position is used; an L fault where L is
/// assigned; "reflect-wrong-sign" at the reflect() call; gl_Position faults at the gl_Position assignment.
/// The stage whose source shows `fault` on the fragment path: the fragment shader, except for the vertex's,
/// the normal's and gl_Position's transforms and what the vertex shader computes for the fragment shader (L, V,
/// or the whole lighting).
enum class Stage { Vertex, Fragment };
Stage faultStage(model::FaultId fault);

std::optional<int> faultLine(model::FaultId fault, const SourceFacts& facts, const bind::Binding& binding);

}  // namespace grader::diagnose
