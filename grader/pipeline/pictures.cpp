#include "grader/pipeline/pictures.h"

#include <set>

#include "grader/pipeline/shared_jobs.h"

namespace grader::pipeline {

std::vector<PictureChoice> pictureChoices(const GradingSetup& setup, const SubmissionResult& result, std::size_t limit) {
  std::vector<PictureChoice> chosen;
  if (!result.reference || result.outputs.size() != setup.scenarios.size()) return chosen;
  std::set<std::size_t> taken;
  const auto choose = [&](std::optional<std::size_t> s, const std::string& why) {
    if (s && chosen.size() < limit && taken.insert(*s).second) chosen.push_back({*s, why});
  };
  for (const score::CriterionResult& c : result.score.criteria)
    if (!c.passed && c.worst) choose(findScenario(setup.scenarios, c.worst->scenarioId), "the worst case of '" + c.title + "'");
  for (const char* view : {"base", "camera-orbit-60", "light-left"}) choose(findScenario(setup.scenarios, view), "a reference view");
  return chosen;
}

void drawFragmentPictures(const GradingSetup& setup, const sandbox::WorkerRequest& request, SubmissionResult& result,
                          sandbox::WorkerProcess& worker, const std::optional<std::string>& identity,
                          sandbox::GlSettings gl) {
  const std::vector<PictureChoice> chosen = pictureChoices(setup, result);
  if (chosen.empty() || !result.binding) return;
  sandbox::WorkerRequest pictures = request;
  pictures.scenarios.clear();
  for (const PictureChoice& c : chosen) pictures.scenarios.push_back(setup.scenarios[c.scenario]);
  pictures.pictureBinding = *result.binding;
  pictures.pictureSize = kPictureSize;
  bool shared = false;
  const auto runAlone = [&] {
    return gl == sandbox::GlSettings::MesaDefault ? worker.runUnderMesaDefaults(pictures) : worker.run(pictures);
  };
  const sandbox::WorkerRun run =
      setup.sharedJobs != nullptr ? setup.sharedJobs->run(identity, pictures, runAlone, shared) : runAlone();
  result.seconds += run.seconds;
  if (run.exit != sandbox::WorkerExit::Finished) {
    result.picturesProblem = std::string("the worker that draws them stopped (") + sandbox::workerExitName(run.exit) +
                             (run.detail.empty() ? std::string() : ": " + run.detail) + ")";
    return;
  }
  if (run.result->status != sandbox::WorkerStatus::Ok) {
    const Diagnostics& d = run.result->diagnostics;
    result.picturesProblem = std::string("the GL could not draw them: ") + sandbox::workerStatusName(run.result->status) +
                             (d.empty() ? std::string() : ": " + d.front().message);
    return;
  }
  result.pixelPictures = run.result->pictures;
}

}  // namespace grader::pipeline
