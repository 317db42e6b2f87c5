#include "grader/program/project/project.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <tuple>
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
    while (words >> word) {
      // $$PWD (and its spellings) is the .pro's own folder, which these paths are relative to anyway.
      for (const char* pwd : {"$$PWD/", "$${PWD}/", "$$_PRO_FILE_PWD_/", "$${_PRO_FILE_PWD_}/"})
        if (word.rfind(pwd, 0) == 0) word = word.substr(std::string(pwd).size());
      out.push_back(word);
    }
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

bool isHeaderLike(const fs::path& file) {
  const std::string ext = file.extension().string();
  return ext == ".h" || ext == ".hpp" || ext == ".hh" || ext == ".hxx" || ext == ".ui";
}

/// The header-like files (and .ui forms) under `folder`, outside build folders, as (path relative to
/// `folder`, text); at most a few hundred of at most 1 MiB each.
void collectHeaders(const fs::path& folder, std::vector<std::pair<std::string, std::string>>& out) {
  constexpr std::size_t kMaxHeaders = 400;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec), end; it != end && out.size() < kMaxHeaders;
       it.increment(ec)) {
    if (ec) break;
    if (it->is_directory() && !it->is_symlink() && isBuildClutter(it->path().filename().string())) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file() || it->is_symlink() || !isHeaderLike(it->path())) continue;
    out.emplace_back(it->path().lexically_relative(folder).generic_string(), readText(it->path(), 1u << 20));
  }
}

/// `text` without C and C++ comments and with string literals emptied (quotes kept).
std::string withoutCommentsAndStrings(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "//") == 0) {
      while (i < text.size() && text[i] != '\n') ++i;
      out += '\n';
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t close = text.find("*/", i + 2);
      i = close == std::string::npos ? text.size() : close + 1;
      out += ' ';
    } else if (text[i] == '"') {
      out += '"';
      for (++i; i < text.size() && text[i] != '"' && text[i] != '\n'; ++i)
        if (text[i] == '\\') ++i;
      out += '"';
    } else {
      out += text[i];
    }
  }
  return out;
}

bool mentionsWord(const std::string& text, const std::string& word) {
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool before = at == 0 || !(std::isalnum(static_cast<unsigned char>(text[at - 1])) || text[at - 1] == '_');
    const std::size_t after = at + word.size();
    const bool behind = after >= text.size() || !(std::isalnum(static_cast<unsigned char>(text[after])) || text[after] == '_');
    if (before && behind) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool definesMain(const fs::path& file) {
  static const std::regex main(R"(\bint\s+main\s*\()");
  const std::string text = withoutCommentsAndStrings(readText(file, 1u << 20));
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

std::string harnessSource() { return std::string(harnessFiles().front().text); }

Result<TopLevelWindow> findTopLevelWindow(const std::vector<std::pair<std::string, std::string>>& headers,
                                          const std::vector<std::pair<std::string, std::string>>& courseHeaders) {
  struct ClassInfo {
    std::string header;
    std::vector<std::string> bases;
    bool abstract = false;
    bool course = false;  ///< a class of the course's files: a base, never the window shown
  };
  std::map<std::string, ClassInfo> classes;
  std::vector<std::pair<std::string, std::string>> forms;  // .ui: (its class, its text)
  static const std::regex declaration(R"(\b(?:class|struct)\s+(?:[A-Za-z_]\w*\s+)*?([A-Za-z_]\w*)\s*(?:final\s*)?:\s*([^{;]*)\{)");
  static const std::regex pureVirtual(R"(\)\s*(?:const\s*)?=\s*0\s*;)");
  static const std::regex uiClass(R"(<class>\s*([A-Za-z_]\w*)\s*</class>)");
  std::vector<std::tuple<std::string, std::string, bool>> all;
  for (const auto& [path, raw] : headers) all.emplace_back(path, raw, false);
  for (const auto& [path, raw] : courseHeaders) all.emplace_back(path, raw, true);
  for (const auto& [path, raw, course] : all) {
    if (fs::path(path).extension() == ".ui") {
      std::smatch m;
      if (std::regex_search(raw, m, uiClass)) forms.emplace_back(m[1].str(), raw);
      continue;
    }
    const std::string text = withoutCommentsAndStrings(raw);
    for (std::sregex_iterator it(text.begin(), text.end(), declaration), end; it != end; ++it) {
      ClassInfo info;
      info.header = path;
      std::istringstream list((*it)[2].str());
      std::string base;
      while (std::getline(list, base, ',')) {
        if (const std::size_t angle = base.find('<'); angle != std::string::npos) base.resize(angle);
        std::istringstream words(base);
        std::string word, last;
        while (words >> word)
          if (word != "public" && word != "protected" && word != "private" && word != "virtual") last = word;
        if (const std::size_t colons = last.rfind("::"); colons != std::string::npos) last = last.substr(colons + 2);
        if (!last.empty()) info.bases.push_back(last);
      }
      // The class's body, for its pure virtual functions (an abstract class cannot be shown).
      std::size_t depth = 0, close = static_cast<std::size_t>(it->position(0) + it->length(0)) - 1;
      for (; close < text.size(); ++close) {
        if (text[close] == '{') ++depth;
        if (text[close] == '}' && --depth == 0) break;
      }
      const std::size_t open = static_cast<std::size_t>(it->position(0) + it->length(0));
      info.abstract = std::regex_search(text.substr(open, close > open ? close - open : 0), pureVirtual);
      info.course = course;
      // The course's copy of a class wins over the student's (the build uses the course's).
      if (course) classes.erase((*it)[1].str());
      classes.emplace((*it)[1].str(), std::move(info));
    }
  }
  // Whether a class reaches `root` (or any Qt window class when root is empty) through its bases.
  const std::vector<std::string> qtWindows = {"QWidget", "QMainWindow", "QDialog", "QFrame", "QOpenGLWidget"};
  const auto reaches = [&](const std::string& name, const std::string& root) {
    std::vector<std::string> todo = {name};
    std::set<std::string> seen;
    while (!todo.empty()) {
      const std::string c = todo.back();
      todo.pop_back();
      if (!seen.insert(c).second) continue;
      if (root.empty() ? std::find(qtWindows.begin(), qtWindows.end(), c) != qtWindows.end() : c == root) return true;
      const auto found = classes.find(c);
      if (found != classes.end()) todo.insert(todo.end(), found->second.bases.begin(), found->second.bases.end());
    }
    return false;
  };
  std::vector<std::string> windows, glWidgets;
  for (const auto& [name, info] : classes) {
    if (info.abstract || info.course || !reaches(name, "")) continue;
    (reaches(name, "QOpenGLWidget") ? glWidgets : windows).push_back(name);
  }
  const auto result = [&](const std::string& name) { return TopLevelWindow{name, classes.at(name).header}; };
  if (windows.size() == 1) return result(windows.front());
  if (windows.size() > 1) {
    // The form that holds a GL widget: its header, or the .ui it sets up, names one.
    std::vector<std::string> holding;
    for (const std::string& w : windows) {
      std::string text;
      for (const auto& [path, raw] : headers)
        if (path == classes.at(w).header) text = raw;
      bool holds = false;
      for (const std::string& g : glWidgets) holds = holds || mentionsWord(text, g);
      for (const auto& [uiName, uiText] : forms) {
        if (!mentionsWord(text, uiName)) continue;
        for (const std::string& g : glWidgets) holds = holds || mentionsWord(uiText, g);
      }
      if (holds) holding.push_back(w);
    }
    if (holding.size() == 1) return result(holding.front());
    return fail("the project has no main() and several window classes it could show (" + joined(windows) +
                    "): the grader cannot tell which one the program opens",
                {}, "hand in the project's main.cpp, the one that shows the window");
  }
  std::vector<std::string> leaves;
  for (const std::string& g : glWidgets) {
    bool derived = false;
    for (const std::string& other : glWidgets) {
      const ClassInfo& info = classes.at(other);
      derived = derived || std::find(info.bases.begin(), info.bases.end(), g) != info.bases.end();
    }
    if (!derived) leaves.push_back(g);
  }
  if (leaves.size() == 1) return result(leaves.front());
  if (leaves.empty())
    return fail("the project has no main() and no window class (a QWidget, QMainWindow or QOpenGLWidget) in its headers",
                {}, "hand in the project's main.cpp and the headers of its window classes");
  return fail("the project has no main() and several GL widget classes it could show (" + joined(leaves) +
                  "): the grader cannot tell which one the program opens",
              {}, "hand in the project's main.cpp, the one that shows the window");
}

std::string generatedMainSource(const TopLevelWindow& window, const std::string& includePath) {
  return "// Written by the grader: the project has no main(). It shows " + window.className +
         ", as the course's main.cpp does.\n"
         "#include <QApplication>\n"
         "#include \"" + includePath + "\"\n\n"
         "int main(int argc, char** argv) {\n"
         "  QApplication app(argc, argv);\n"
         "  " + window.className + " window;\n"
         "  window.show();\n"
         "  return app.exec();\n"
         "}\n";
}

Result<StudentProject> findStudentProject(const fs::path& submission, const fs::path& skeleton) {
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
  const fs::path proFolder = project.proFile.parent_path();
  std::string missingMain;
  for (const std::string& source : proSources(pro)) {
    const fs::path file = proFolder / source;
    if (fs::is_regular_file(file, ec) && definesMain(file)) {
      project.mainSource = fs::path(source).lexically_normal().generic_string();
      break;
    }
    if (fs::path(source).filename() == "main.cpp" && source.find('$') == std::string::npos && !fs::exists(file, ec))
      missingMain = fs::path(source).lexically_normal().generic_string();
  }
  if (!project.mainSource.empty()) return project;
  // A main() in a source the .pro names some other way ($$VARIABLE/main.cpp): the student's, kept.
  for (fs::recursive_directory_iterator it(proFolder, fs::directory_options::none, ec), end; it != end; it.increment(ec)) {
    if (ec) break;
    if (it->is_directory() && !it->is_symlink() && isBuildClutter(it->path().filename().string())) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (it->is_regular_file() && !it->is_symlink() && (ext == ".cpp" || ext == ".cc" || ext == ".cxx") && definesMain(it->path())) {
      project.mainSource = it->path().lexically_relative(proFolder).generic_string();
      return project;
    }
  }
  // No main() at all: the grader writes one that shows the project's window.
  std::vector<std::pair<std::string, std::string>> headers, courseHeaders;
  collectHeaders(proFolder, headers);
  collectHeaders(skeleton, courseHeaders);
  Result<TopLevelWindow> window = findTopLevelWindow(headers, courseHeaders);
  const std::string proName = project.proFile.lexically_relative(submission).generic_string();
  if (!window) {
    const Diagnostic& why = window.diagnostics().front();
    return fail(why.message, {proName, 0, 0}, why.hint);
  }
  project.generatedMainShows = *window;
  project.generatedMainPath = missingMain;
  project.notes.push_back({Severity::Note, {proName, 0, 0},
                           "the project has no main()" + (missingMain.empty() ? std::string() : " (" + missingMain + " is missing)") +
                               ": the grader ran it with a main() of its own that shows " + window->className + " (" +
                               window->header + ")",
                           "hand in the whole project, main.cpp included"});
  return project;
}

Result<BuildTree> layOutBuildTree(const StudentProject& project, const fs::path& skeleton, const std::string& harness,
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
  fs::create_directories(workFolder / "grader", ec);
  const auto write = [](const fs::path& file, const std::string& text) {
    std::error_code ignored;
    fs::create_directories(file.parent_path(), ignored);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    return static_cast<bool>(out);
  };
  if (!write(workFolder / "grader" / "grader_harness.cpp", harness)) return fail("the grader could not write its harness into the build tree");
  tree.graderSources.push_back(kHarnessSourceInside);
  if (project.generatedMainShows) {
    const std::string main = generatedMainSource(*project.generatedMainShows, tree.insideProjectDir + "/" + project.generatedMainShows->header);
    const bool written = project.generatedMainPath.empty() ? write(workFolder / "grader" / "grader_main.cpp", main)
                                                           : write(tree.projectDir / project.generatedMainPath, main);
    if (!written) return fail("the grader could not write the main() it made for the project");
    if (project.generatedMainPath.empty()) tree.graderSources.push_back("/work/grader/grader_main.cpp");
  }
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
