#pragma once
/// The program path's first stage: find the student's Qt project in a submission and lay out the tree the
/// grader builds: the student's files, the course files of the rubric's skeleton over them (never the
/// student's copies), and the grader's harness main in place of the student's main.cpp.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "grader/core/result.h"

namespace grader::program {

/// A student's qmake project, as found.
struct StudentProject {
  std::filesystem::path submission;  ///< the submission folder
  std::filesystem::path proFile;     ///< the .pro file, absolute
  std::filesystem::path folder;      ///< its folder, relative to the submission ("" when at the top)
  std::string mainSource;            ///< the source holding main(), relative to the project folder ("main.cpp")
  int parentLevels = 0;              ///< how many "../" the .pro reaches above its folder (../../Model: 2)
  Diagnostics notes;                 ///< which of several projects was taken, and why
};

/// Finds the qmake project of a submission: the .pro files outside build folders, the shallowest first
/// (then the one whose folder holds MyGLWidget.cpp, then by name). Fails with the reason (no .pro, a CMake
/// project only) in the student's terms.
Result<StudentProject> findStudentProject(const std::filesystem::path& submission);

/// The tree to build, under a work folder.
struct BuildTree {
  std::filesystem::path root;          ///< the work folder (seen as /work in the sandbox)
  std::filesystem::path projectDir;    ///< the project's folder in the tree, absolute
  std::string insideProjectDir;        ///< the same, as the sandbox sees it ("/work/src/n1/Lab3")
  std::string proFileName;             ///< "Lab3.pro"
  /// Prefixes of paths as the compiler prints them (inside the sandbox) -> how a student names them.
  std::vector<std::pair<std::string, std::string>> displayPrefixes;
  std::vector<std::string> courseFiles;  ///< paths (relative to the project folder) that came from the skeleton
};

/// Lays out `project` under `workFolder`/src: the submission's files (links and special files left out),
/// nested deep enough for its "../" paths to stay inside the tree; the skeleton's top-level entries copied
/// beside the .pro and into every folder above it up to the tree's root (a "../../Model" finds the course's);
/// `harnessMain` written over the project's main source; `spyLibrary` copied to `workFolder`/grader/.
Result<BuildTree> layOutBuildTree(const StudentProject& project, const std::filesystem::path& skeleton,
                                  const std::string& harnessMain, const std::filesystem::path& spyLibrary,
                                  const std::filesystem::path& workFolder);

/// The grader's harness main (grader/program/harness/harness_main.cpp), built into the grader.
std::string harnessMainSource();

}  // namespace grader::program
