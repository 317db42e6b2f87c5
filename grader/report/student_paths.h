#pragma once
/// What a student is shown names files relative to their own submission, never by where the grading machine
/// keeps it ("/autograder/submission", "grader-results/intake/12345", an instructor's home folder).

#include "grader/pipeline/grade_submission.h"

namespace grader::report {

/// `result` with the submission's folder taken out of every text a student reads (the summary, the
/// criteria's explanations, each diagnostic's message, hint and file, the submission itself):
/// "FOLDER/shaders/x.vert" becomes "shaders/x.vert", "FOLDER" alone becomes "your submission". The folder is
/// known from where the graded shader is on disk (shaderFile less shaderPath), from the submission when it is
/// a path, and from the file of an error without a line (the locator's and intake's refusals name the folder
/// there). Paths a student wrote themselves (a shader's #include, a file name in their archive) are left as
/// they are.
pipeline::SubmissionResult relativeToSubmission(pipeline::SubmissionResult result);

}  // namespace grader::report
