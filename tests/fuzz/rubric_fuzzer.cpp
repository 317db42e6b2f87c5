// Fuzz target: the rubric loader. Any bytes are rubric text; parseRubric must return a rubric or
// diagnostics, never crash, hang or let an exception out. A rubric it accepts must give its scenarios.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "grader/rubric/load.h"
#include "grader/rubric/rubric.h"
#include "grader/scene/harness_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace grader;
  static const scene::HarnessScene kScene = scene::makeHarnessScene();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Result<rubric::Rubric> rubric = rubric::parseRubric(text, "fuzz.toml");
  if (rubric.ok()) {
    const std::vector<Scenario> scenarios = rubric::rubricScenarios(*rubric, kScene);
    (void)scenarios;
  }
  return 0;
}
