#pragma once
/// The report stage: results in the formats people and tools read. Writers return text; the CLI decides
/// where it goes.

#include <string>
#include <vector>

#include "grader/diagnose/catalogue.h"
#include "grader/pipeline/grade_submission.h"

namespace grader::report {

/// What every writer needs besides the result: the rubric it was graded with and the fault texts.
struct ReportContext {
  const rubric::Rubric& rubric;
  const diagnose::Catalogue& catalogue;
  diagnose::Language language = diagnose::Language::English;
};

struct TextOptions {
  bool colour = false;    ///< ANSI colours (a terminal)
  bool verbose = false;   ///< per-scenario table too
};

/// One submission for a person at a terminal: verdict, per-criterion pass/fail and points, the worst
/// scenario of each failed criterion, then the diagnostics with the offending source line.
/// `source` is the shader's text (for quoting lines); may be empty.
std::string textReport(const pipeline::SubmissionResult& result, const ReportContext& context,
                       const std::string& source, const TextOptions& options);

/// The same as textReport as JSON (schema "grader-result/1"). Holds nothing that varies from run to run
/// (no timings, no host or GL version): the same submission and rubric give the same bytes.
std::string jsonReport(const pipeline::SubmissionResult& result, const ReportContext& context);

/// What plays each role of the shader and how it was found (`check -v`): "light_position  uniform 'lp' (vec3),
/// line 12: what it does (experiment)".
std::string bindingTable(const bind::Binding& binding, const probe::ProbeReport& probe);

/// "NormalMatrix without the inverse transpose + gl_Position without the projection", or "" for none.
std::string faultTitles(const model::FaultSet& faults, const ReportContext& context);

}  // namespace grader::report
