#pragma once
/// The report stage's writers for the tools that read one student's result: CI test reporters (JUnit XML),
/// GitHub Actions (workflow-command annotations and a Markdown step summary) and Gradescope (results.json).
/// Each is a pure function returning text: no clock, no file system, no environment. The same result and
/// rubric give the same bytes (no timings: every `time` is "0", Gradescope's execution_time is left out).
/// Student text (paths, compiler messages, quoted source lines) is escaped for each format.

#include <string>

#include "grader/pipeline/grade_submission.h"
#include "grader/report/report.h"

namespace grader::report {

/// JUnit XML, as Jenkins, GitLab and GitHub test reporters read it, valid against the Jenkins xUnit plugin's
/// junit-10.xsd (tests/e2e/junit-10.xsd):
///   <testsuites name tests failures errors time>
///     <testsuite name tests failures errors skipped time file="SHADER">
///       <properties> verdict, summary, score, max-score, rubric, shader </properties>
///       <testcase classname="shader-grader.RUBRIC_ID" name="CRITERION_ID: TITLE" time="0">...
/// One test case per rubric criterion, in the rubric's order:
///  - passed: an empty test case;
///  - failed (the shader was graded: it ran, or did not compile, or lacked an input): a
///    <failure message="EXPLANATION" type="VERDICT"> whose body holds the explanation, the worst scenario,
///    the rubric's deductions, the diagnosis (fault titles, explanation, fix, file:line and the quoted line)
///    and the compiler's messages;
///  - not graded (timed out, crashed, no shader, refused, internal error: pipeline::isGraded false): an
///    <error message="SUMMARY" type="VERDICT"> in every criterion, so a dashboard keeps one test per
///    criterion from run to run and shows these runs as errors (the grader's or the environment's fault),
///    never as the student's failures.
/// Where the failure is: junit-10.xsd has no file or line on <testcase>, so the shader's path (as
/// githubAnnotationPath gives it) is the suite's `file`, and a failure or error with a line of the shader (a
/// fault the criterion's deductions or output name, else a compile error) ends with "at SHADER:LINE", which
/// action-junit-report reads as the annotation's line.
/// A rubric without criteria gives one test case named "grading" holding the verdict.
/// XML 1.0 throughout: & < > escaped (and " ' in attributes), characters XML 1.0 forbids dropped (C0 controls
/// but tab, newline and carriage return; U+FFFE, U+FFFF), malformed UTF-8 replaced with U+FFFD. `source` is
/// the shader's text (for quoting lines); may be empty.
std::string junitReport(const pipeline::SubmissionResult& result, const ReportContext& context,
                        const std::string& source);

struct GithubOptions {
  /// Prepended to the shader's path in annotations ("course/" when the grader ran in a sub-folder of the
  /// repository). Empty: the path as given on the command line, which is relative to the repository when the
  /// grader runs at its root, as a workflow does.
  std::string pathPrefix;
};

/// The shader's path for annotations: the submission when it is the shader file itself, else the submission
/// folder joined with the graded shader's path; the submission alone when no shader was found. `pathPrefix`
/// in front, "./" and "//" folded away.
std::string githubAnnotationPath(const pipeline::SubmissionResult& result, const GithubOptions& options);

/// GitHub Actions workflow commands, one per line, each of the form
///   ::(error|warning|notice) file=PATH,line=N,title=TITLE::MESSAGE
///  - ::error for every error diagnostic (compile errors with their hint) and every fault of the diagnosis
///    (the best match of colours and of gl_Position: its explanation and fix), at its line;
///  - ::warning for warnings, ::notice for notes (which of several shaders was graded);
///  - last, one ::notice with the verdict, the score and the failed criteria.
/// A message without a line (an interface error, a fault the source does not pin down, the verdict) is put
/// on line 1 of the shader, as GitHub shows a file's annotations. Escaped as GitHub's toolkit does: in the
/// message % -> %25, CR -> %0D, LF -> %0A; in properties (file, title) also : -> %3A and , -> %2C.
std::string githubAnnotations(const pipeline::SubmissionResult& result, const ReportContext& context,
                              const GithubOptions& options);

/// A Markdown step summary (the text to append to $GITHUB_STEP_SUMMARY): the verdict and score, a table of
/// the criteria, the diagnosis with the fix and the quoted line, and the compiler's messages. Text from the
/// submission is Markdown-escaped; quoted source lines are fenced code.
std::string githubStepSummary(const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source, const GithubOptions& options);

/// Gradescope's results.json (the autograder specification's format):
///   {"score", "output", "output_format": "text", "visibility", "stdout_visibility": "hidden",
///    "tests": [{"name", "number", "score", "max_score", "status": "passed"|"failed", "output",
///               "visibility"}],
///    "extra_data": {"schema": "grader-gradescope/1", "verdict", "graded", "rubric", "max_score"}}
/// One test per criterion, its output the criterion's explanation and the diagnosis (as in junitReport).
/// The visibility of the whole and of each test is the rubric's [gradescope] visibility ("visible" by
/// default), but "visible" for the criteria of its visible_criteria. Files are named relative to the
/// submission (relativeToSubmission): never the grading machine's /autograder/submission.
/// "execution_time" is left out: the output stays deterministic. A submission that could not be graded
/// scores 0 with every test failed and the reason in "output" (extra_data.graded false says it was not the
/// student's mistake that cost the points).
std::string gradescopeResults(const pipeline::SubmissionResult& result, const ReportContext& context,
                              const std::string& source);

/// Escapers, public for their tests.
/// XML attribute values: & < > " ' as entities, tab/LF/CR as character references (they survive attribute
/// normalisation), forbidden characters dropped, malformed UTF-8 as U+FFFD.
std::string xmlEscapeAttribute(const std::string& text);
/// XML character data: the same, but quotes, tab and LF kept as they are (CR as &#13;).
std::string xmlEscapeText(const std::string& text);
/// GitHub workflow-command data (the message).
std::string githubEscapeData(const std::string& text);
/// GitHub workflow-command property values (file, title).
std::string githubEscapeProperty(const std::string& text);
/// Inline Markdown: the characters Markdown (and GitHub's) give a meaning to anywhere in a line
/// (\ ` * _ [ ] < > | ~ & ! $ #) are backslash-escaped, and those that only do at the start of a line
/// (- + = and the "." or ")" of "1." "1)") there; line breaks become spaces and control characters are
/// dropped, so the text is safe in a paragraph and in a table cell.
std::string markdownEscape(const std::string& text);

}  // namespace grader::report
