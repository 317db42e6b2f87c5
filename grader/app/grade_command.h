#pragma once
/// `grader grade INPUT`: grade a whole class (a folder of student folders or archives, or Moodle's
/// download-all archive) with N workers, journaled so that --resume finishes an interrupted run, and write
/// the gradebook, results.json, a manifest and a report per student into --out.

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>

#include "grader/app/common.h"

namespace grader::app {

struct GradeOptions {
  std::string input;
  std::string outFolder = "grader-results";
  std::size_t workers = 0;  ///< 0: one per core
  bool resume = false;
  std::string shard;        ///< "K/N", or empty
  double maxSubmissionMiB = 64.0;
  std::optional<double> maxClassMiB;  ///< unset: half the free space of the output folder's disk
  bool keepIntake = false;            ///< keep intake's copies of the students' files
  bool quiet = false;       ///< no progress
  bool html = true;         ///< report.html with pictures per student
  std::string moodleWorksheet;  ///< the grading worksheet Moodle gave, to fill as gradebook.csv; "" for none
  std::string gradebookLanguage;  ///< en | ca | es: gradebook.csv's headers (no worksheet); "": the rubric's
  bool ungradedAsZero = false;  ///< 0 rather than an empty grade for students who could not be graded
  RubricOptions rubric;
  OutputOptions output;
};

CLI::App* addGradeCommand(CLI::App& app, GradeOptions& options);
int runGrade(const GradeOptions& options);

}  // namespace grader::app
