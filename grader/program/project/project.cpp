#include "grader/program/project/project.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

#include "grader/program/project/harness_source.h"

namespace grader::program {
namespace {

namespace fs = std::filesystem;

bool isBuildClutter(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.rfind("build", 0) == 0 || lower == ".git" || lower == "__macosx" || lower == ".qtc_clangd" ||
         lower == "debug" || lower == "release";
}

std::string readText(const fs::path& file, std::size_t limit = 4u << 20) {
  std::ifstream in(file, std::ios::binary);
  std::string text(limit, '\0');
  in.read(text.data(), static_cast<std::streamsize>(limit));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

/// The files a .pro names in SOURCES (with its line continuations), relative to its folder.
std::vector<std::string> proSources(const std::string& pro) {
  std::string joined;
  for (std::size_t i = 0; i < pro.size(); ++i) {
    if (pro[i] == '\\' && i + 1 < pro.size() && (pro[i + 1] == '\n' || pro[i + 1] == '\r')) {
      while (i + 1 < pro.size() && (pro[i + 1] == '\n' || pro[i + 1] == '\r')) ++i;
      joined += ' ';
    } else {
      joined += pro[i];
    }
  }
  std::vector<std::string> out;
  std::istringstream lines(joined);
  std::string line;
  const std::regex sources(R"(^\s*SOURCES\s*\+?=\s*(.*)$)");
  while (std::getline(lines, line)) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::smatch m;
    if (!std::regex_match(line, m, sources)) continue;
    std::istringstream words(m[1].str());
    std::string word;
    while (words >> word) out.push_back(word);
  }
  return out;
}

/// How many "../" a .pro's paths climb at most.
int parentLevelsOf(const std::string& pro) {
  int most = 0;
  const std::regex climb(R"(((?:\.\./)+))");
  for (std::sregex_iterator it(pro.begin(), pro.end(), climb), end; it != end; ++it)
    most = std::max(most, static_cast<int>((*it)[1].length() / 3));
  return std::min(most, 8);
}

bool definesMain(const fs::path& file) {
  static const std::regex main(R"(\bint\s+main\s*\()");
  const std::string text = readText(file, 1u << 20);
  return std::regex_search(text, main);
}

/// Copies `from` into `to` (files and folders; links and special files are left out), over what is there.
void copyTree(const fs::path& from, const fs::path& to, std::error_code& ec) {
  const fs::file_status status = fs::symlink_status(from, ec);
  if (ec) return;
  if (fs::is_regular_file(status)) {
    fs::create_directories(to.parent_path(), ec);
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    return;
  }
  if (!fs::is_directory(status)) return;
  fs::create_directories(to, ec);
  for (const fs::directory_entry& entry : fs::directory_iterator(from, ec)) {
    copyTree(entry.path(), to / entry.path().filename(), ec);
    if (ec) return;
  }
}

}  // namespace

std::string harnessMainSource() { return std::string(harnessFiles().front().text); }

Result<StudentProject> findStudentProject(const fs::path& submission) {
  std::error_code ec;
  if (!fs::is_directory(submission, ec))
    return fail("the program criteria need the Qt project: " + submission.string() + " is not a folder", {submission.string(), 0, 0},
                "hand in the whole project folder (the .pro, the sources and shaders/)");
  std::vector<fs::path> pros;
  bool cmakeOnly = false;
  for (fs::recursive_directory_iterator it(submission, fs::directory_options::none, ec), end; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (it->is_directory() && !it->is_symlink() && isBuildClutter(name)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file() && !it->is_symlink()) {
      if (it->path().extension() == ".pro") pros.push_back(it->path());
      if (name == "CMakeLists.txt") cmakeOnly = true;
    }
  }
  if (pros.empty()) {
    if (cmakeOnly)
      return fail("the project has a CMakeLists.txt but no qmake project (.pro): the grader builds the course's qmake "
                  "projects only",
                  {submission.string(), 0, 0}, "hand in the project with its .pro file, as the course gave it");
    return fail("no Qt project (.pro file) in the submission, so the program criteria cannot be checked", {submission.string(), 0, 0},
                "hand in the whole Qt project folder, with its .pro file");
  }
  const auto depth = [&](const fs::path& p) { return std::distance(p.lexically_relative(submission).begin(), p.lexically_relative(submission).end()); };
  std::sort(pros.begin(), pros.end(), [&](const fs::path& a, const fs::path& b) {
    const bool aWidget = fs::exists(a.parent_path() / "MyGLWidget.cpp"), bWidget = fs::exists(b.parent_path() / "MyGLWidget.cpp");
    if (depth(a) != depth(b)) return depth(a) < depth(b);
    if (aWidget != bWidget) return aWidget;
    return a < b;
  });
  StudentProject project;
  project.submission = submission;
  project.proFile = pros.front();
  project.folder = pros.front().parent_path().lexically_relative(submission);
  if (project.folder == ".") project.folder.clear();
  if (pros.size() > 1) {
    std::string others;
    for (std::size_t i = 1; i < pros.size(); ++i) others += (others.empty() ? "" : ", ") + pros[i].lexically_relative(submission).string();
    project.notes.push_back({Severity::Note, {project.proFile.lexically_relative(submission).string(), 0, 0},
                             "several Qt projects: the grader built " + project.proFile.lexically_relative(submission).string() +
                                 " (the shallowest); not " + others,
                             ""});
  }
  const std::string pro = readText(project.proFile);
  project.parentLevels = parentLevelsOf(pro);
  for (const std::string& source : proSources(pro)) {
    const fs::path file = project.proFile.parent_path() / source;
    if (fs::is_regular_file(file, ec) && definesMain(file)) {
      project.mainSource = fs::path(source).lexically_normal().string();
      break;
    }
  }
  if (project.mainSource.empty())
    return fail("the Qt project " + project.proFile.filename().string() + " lists no source with main() in SOURCES",
                {project.proFile.lexically_relative(submission).string(), 0, 0},
                "keep the course's main.cpp in the project (the grader replaces it with its own to run the program)");
  return project;
}

Result<BuildTree> layOutBuildTree(const StudentProject& project, const fs::path& skeleton, const std::string& harnessMain,
                                  const fs::path& spyLibrary, const fs::path& workFolder) {
  std::error_code ec;
  BuildTree tree;
  tree.root = workFolder;
  // Deep enough that the .pro's "../" stay inside the tree: the submission nested under n1/.../nK.
  const int projectDepth = static_cast<int>(std::distance(project.folder.begin(), project.folder.end()));
  const int extra = std::max(0, project.parentLevels - projectDepth);
  fs::path top = workFolder / "src";
  std::string insideTop = "/work/src";
  for (int i = 1; i <= extra; ++i) {
    top /= "n" + std::to_string(i);
    insideTop += "/n" + std::to_string(i);
  }
  fs::create_directories(top, ec);
  copyTree(project.submission, top, ec);
  if (ec) return fail("the grader could not copy the submission to build it: " + ec.message());
  tree.projectDir = project.folder.empty() ? top : top / project.folder;
  tree.insideProjectDir = insideTop + (project.folder.empty() ? "" : "/" + project.folder.generic_string());
  tree.proFileName = project.proFile.filename().string();
  // The course files: beside the .pro and in every folder above it within the tree.
  for (const fs::directory_entry& entry : fs::directory_iterator(skeleton, ec)) {
    for (fs::path level = tree.projectDir;; level = level.parent_path()) {
      fs::remove_all(level / entry.path().filename(), ec);
      copyTree(entry.path(), level / entry.path().filename(), ec);
      if (level == workFolder / "src" || level.string().size() <= (workFolder / "src").string().size()) break;
    }
    tree.courseFiles.push_back(entry.path().filename().string());
  }
  if (ec) return fail("the grader could not copy the course files of " + skeleton.string() + ": " + ec.message());
  {
    std::ofstream main(tree.projectDir / project.mainSource, std::ios::binary | std::ios::trunc);
    main << harnessMain;
    if (!main) return fail("the grader could not write its harness main into the build tree");
  }
  fs::create_directories(workFolder / "grader", ec);
  fs::copy_file(spyLibrary, workFolder / "grader" / "gl_spy.so", fs::copy_options::overwrite_existing, ec);
  if (ec) return fail("the grader could not copy its GL spy " + spyLibrary.string() + ": " + ec.message());
  fs::create_directories(workFolder / "out", ec);
  // How the student names the files the compiler names.
  const std::string folder = project.folder.empty() ? "" : project.folder.generic_string() + "/";
  tree.displayPrefixes.push_back({tree.insideProjectDir + "/", folder});
  tree.displayPrefixes.push_back({insideTop + "/", ""});
  tree.displayPrefixes.push_back({"/work/src/", ""});
  return tree;
}

}  // namespace grader::program
