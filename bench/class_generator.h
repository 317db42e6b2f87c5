#pragma once
// The synthetic classes the class benchmarks grade, made from every sample of the project.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace grader::bench {

namespace fs = std::filesystem;

/// The class: `students` folders made from the samples in turn, each made distinct by a line of code of its
/// own (an unused constant: comments alone would make copies the grader grades once), except the last
/// `duplicateShare` of them: copies of earlier students that differ from them in a comment only. Returns every
/// student's vertex shader.
inline std::vector<fs::path> generateClass(const fs::path& classFolder, std::size_t students, double duplicateShare = 0.0) {
  std::vector<fs::path> samples;
  // Every sample: the default rubric's (submissions-sample/) and the other rubrics' (rubrics/examples/*/).
  for (const auto& entry : fs::directory_iterator(fs::path(GRADER_SOURCE_DIR) / "submissions-sample"))
    if (entry.is_directory()) samples.push_back(entry.path());
  for (const auto& rubric : fs::directory_iterator(fs::path(GRADER_SOURCE_DIR) / "rubrics" / "examples"))
    for (const auto& entry : fs::directory_iterator(rubric.path()))
      if (entry.is_directory()) samples.push_back(entry.path());
  std::sort(samples.begin(), samples.end());
  std::vector<fs::path> shaders, folders;
  const auto unique = static_cast<std::size_t>(std::ceil(static_cast<double>(students) * (1.0 - duplicateShare)));
  for (std::size_t s = 0; s < students; ++s) {
    const bool copy = s >= unique;
    const fs::path from = copy ? folders[(s * 7) % unique] : samples[s % samples.size()];
    const fs::path to = classFolder / (copy ? "copy-" + std::to_string(s)
                                            : from.filename().string() + "-" + std::to_string(s / samples.size()));
    fs::copy(from, to, fs::copy_options::recursive);
    folders.push_back(to);
    for (const auto& entry : fs::recursive_directory_iterator(to)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".vert" && ext != ".vs")) continue;
      if (copy) std::ofstream(entry.path(), std::ios::app) << "\n// a copy\n";
      else std::ofstream(entry.path(), std::ios::app) << "\nconst float graderBenchVariant" << s << " = " << s << ".0;\n";
      shaders.push_back(entry.path());
    }
  }
  return shaders;
}

}  // namespace grader::bench
