#pragma once
/// The program path's first stage: find the student's Qt project in a submission and lay out the tree the
/// grader builds: the student's files, the course files of the rubric's skeleton over them (never the
/// student's copies), and the grader's harness as one more source. The student's main() is kept: whatever
/// window it shows is the one the harness drives. A project without a main() gets one the grader writes,
/// showing the window class found in the project's headers (the form, else the GL widget).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/result.h"

namespace grader::program {

/// A window class a generated main() shows.
struct TopLevelWindow {
  std::string className;  ///< "MyForm"
  std::string header;     ///< its header, relative to the project folder ("MyForm.h")
};

/// A student's qmake project, as found.
struct StudentProject {
  std::filesystem::path submission;  ///< the submission folder
  std::filesystem::path proFile;     ///< the .pro file, absolute
  std::filesystem::path folder;      ///< its folder, relative to the submission ("" when at the top)
  std::string mainSource;            ///< the source holding main(), relative to the project folder; "" when none
  /// When the project has no main(): the window the grader's main shows, and where that main goes (the .pro's
  /// missing main.cpp, else "" for a source of the grader's added to the build).
  std::optional<TopLevelWindow> generatedMainShows;
  std::string generatedMainPath;
  int parentLevels = 0;              ///< how many "../" the .pro reaches above its folder (../../Model: 2)
  Diagnostics notes;                 ///< which of several projects was taken and why; a main() the grader wrote
};

/// Finds the qmake project of a submission: the .pro files outside build folders, the shallowest first
/// (then the one whose folder holds MyGLWidget.cpp, then by name). Fails with the reason (no .pro, a CMake
/// project only, no main() and no window class to show) in the student's terms. `skeleton` (the course
/// files) is searched with the project's headers for the window class when the project has no main().
Result<StudentProject> findStudentProject(const std::filesystem::path& submission, const std::filesystem::path& skeleton);

/// The window class a main() should show, from the project's header texts (path relative to the project
/// folder, text; .ui forms too): the classes deriving, directly or through other classes (of these headers
/// or of `courseHeaders`, the skeleton's, which are never shown themselves), from a Qt widget. A window that
/// is not itself a QOpenGLWidget (the form) comes first: the only one, else the only one whose header or .ui
/// names a GL widget class; then the only most-derived QOpenGLWidget. Fails naming the candidates when
/// several fit, or when none does. Public for its tests.
Result<TopLevelWindow> findTopLevelWindow(const std::vector<std::pair<std::string, std::string>>& headers,
                                          const std::vector<std::pair<std::string, std::string>>& courseHeaders = {});

/// The tree to build, under a work folder.
struct BuildTree {
  std::filesystem::path root;          ///< the work folder (seen as /work in the sandbox)
  std::filesystem::path projectDir;    ///< the project's folder in the tree, absolute
  std::string insideProjectDir;        ///< the same, as the sandbox sees it ("/work/src/n1/Lab3")
  std::string proFileName;             ///< "Lab3.pro"
  /// Prefixes of paths as the compiler prints them (inside the sandbox) -> how a student names them.
  std::vector<std::pair<std::string, std::string>> displayPrefixes;
  std::vector<std::string> courseFiles;  ///< paths (relative to the project folder) that came from the skeleton
  /// Sources of the grader's the build adds to the project's, as the sandbox sees them
  /// ("/work/grader/grader_harness.cpp", and the generated main when it is not one of the .pro's).
  std::vector<std::string> graderSources;
};

/// Where the grader's harness source is in every build tree, as the sandbox sees it.
inline constexpr const char* kHarnessSourceInside = "/work/grader/grader_harness.cpp";

/// Lays out `project` under `workFolder`/src: the submission's files (links and special files left out),
/// nested deep enough for its "../" paths to stay inside the tree; the skeleton's top-level entries copied
/// beside the .pro and into every folder above it up to the tree's root (a "../../Model" finds the course's);
/// `harness` written to `workFolder`/grader/grader_harness.cpp, the generated main (when the project has
/// none) where the project says; `spyLibrary` copied to `workFolder`/grader/.
Result<BuildTree> layOutBuildTree(const StudentProject& project, const std::filesystem::path& skeleton,
                                  const std::string& harness, const std::filesystem::path& spyLibrary,
                                  const std::filesystem::path& workFolder);

/// The grader's harness (grader/program/harness/harness.cpp), built into the grader.
std::string harnessSource();

/// The main() the grader writes for a project without one: a QApplication showing `window`, whose header it
/// includes as `includePath`.
std::string generatedMainSource(const TopLevelWindow& window, const std::string& includePath);

}  // namespace grader::program
