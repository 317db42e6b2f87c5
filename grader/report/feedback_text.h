#pragma once
/// Plain-text pieces of a student's feedback that the tool formats (JUnit, GitHub, Gradescope) share:
/// no colours, no escaping (each writer escapes for its format). Internal to the report stage.

#include <string>

#include "grader/pipeline/grade_submission.h"
#include "grader/report/report.h"

namespace grader::report::feedback {

/// "7", "2.5": points as the text report writes them.
std::string points(double value);

/// Line `line` (1-based) of `source`, or "" when out of range.
std::string sourceLine(const std::string& source, int line);
/// Whether `d` is about the graded vertex shader, whose text the reports quote (not the fragment shader or a
/// project file).
bool quotesShader(const Diagnostic& d, const pipeline::SubmissionResult& result);

/// `text` with every malformed UTF-8 sequence (and encoded surrogates, overlong forms) replaced by U+FFFD.
std::string validUtf8(const std::string& text);

/// The faults of the best match of `output` (colours or gl_Position), the way the text report lists them:
/// "TITLE [id]", the explanation, "fix: ...", "at FILE:LINE" and the quoted line. Also the alternatives when
/// the scenarios cannot tell them apart, or that nothing in the catalogue explains them. "" when correct.
std::string diagnosisText(const diagnose::OutputDiagnosis& output, const char* what,
                          const pipeline::SubmissionResult& result, const ReportContext& context,
                          const std::string& source);

/// Everything the submission as a whole was found to do wrong, in sections: "terms: ...", "diagnosis:",
/// "checks:" (failed relations), then the diagnostics (compiler messages with their hint and quoted line).
/// "" when there is nothing to say.
std::string findingsText(const pipeline::SubmissionResult& result, const ReportContext& context,
                         const std::string& source);

/// A criterion's explanation and the rubric's deductions that gave it its points, one per line.
std::string criterionText(const score::CriterionResult& criterion, const ReportContext& context);

/// What a criterion's test says: its text, then (when it failed) the submission's findings.
std::string criterionFeedback(const score::CriterionResult& criterion,
                              const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source);

}  // namespace grader::report::feedback
