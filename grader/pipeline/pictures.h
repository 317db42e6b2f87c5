#pragma once
/// Which scenarios a report shows in pictures, and on the fragment path the worker job that draws them. The
/// vertex path's pictures need no GL (report/pictures.h draws them from the captured per-vertex outputs); the
/// fragment path's do: once a pair is graded, a second, picture-only worker job draws it as the student's
/// program would (raster/pixel_pictures.h). That job never changes the grade: when it fails, the report says
/// that it has no pictures and why.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "grader/pipeline/grade_submission.h"

namespace grader::pipeline {

struct PictureChoice {
  std::size_t scenario = 0;  ///< index into setup.scenarios
  std::string why;           ///< "the worst case of 'Specular'", "a reference view"
};

/// The scenarios worth showing for `result`: the worst scenario of each failed criterion, then reference views
/// (the base scene, a camera orbit, a moved light), at most `limit`. Empty when the shader did not run.
std::vector<PictureChoice> pictureChoices(const GradingSetup& setup, const SubmissionResult& result, std::size_t limit = 3);

/// Pictures are `size` pixels square.
inline constexpr int kPictureSize = 256;

/// On the fragment path, for a graded `result` of `request`'s pair: asks `worker` for the pictures of
/// pictureChoices(), into result.pixelPictures, or says in result.picturesProblem why there are none.
/// `identity`: the submission's shaders (pipeline/shared_jobs.h), when the class run shares runs; `gl`: the
/// settings its grading ran under (Mesa's defaults draw the pictures of a shader that needed them).
void drawFragmentPictures(const GradingSetup& setup, const sandbox::WorkerRequest& request, SubmissionResult& result,
                          sandbox::WorkerProcess& worker, const std::optional<std::string>& identity = std::nullopt,
                          sandbox::GlSettings gl = sandbox::GlSettings::Fast);

}  // namespace grader::pipeline
