#include "tests/binding-stress/stress_set.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace grader::stress {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

/// The data lines of a TSV file (no header, no blank lines, no '#' comments), with their line numbers.
std::vector<std::pair<int, std::vector<std::string>>> readTable(const fs::path& file, const std::string& header) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  std::vector<std::pair<int, std::vector<std::string>>> rows;
  std::string line;
  int number = 0;
  bool sawHeader = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!sawHeader) {
      if (line != header) throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected the header '" + header + "'");
      sawHeader = true;
      continue;
    }
    rows.emplace_back(number, splitTabs(line));
  }
  return rows;
}

}  // namespace

void PrintTo(const StressShader& shader, std::ostream* out) { *out << shader.path; }

fs::path stressFolder() { return fs::path(GRADER_SOURCE_DIR) / "tests" / "binding-stress"; }

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<StressShader> stressShaders() {
  const fs::path folder = stressFolder();
  const fs::path expectedFile = folder / "expected.tsv";
  const fs::path programsFile = folder / "programs.tsv";

  std::map<std::string, std::string> programs;
  for (const auto& [line, fields] : readTable(programsFile, "path\tprogram")) {
    const std::string where = programsFile.string() + ":" + std::to_string(line) + ": ";
    if (fields.size() != 2) throw std::runtime_error(where + "expected 2 tab-separated fields");
    if (!programs.emplace(fields[0], fields[1]).second) throw std::runtime_error(where + fields[0] + " is listed twice");
  }

  const fs::path todayFile = folder / "today.tsv";
  std::map<std::string, std::string> today;  // no today.tsv: every row must get what its label deserves
  for (const auto& [line, fields] : fs::exists(todayFile) ? readTable(todayFile, "path\ttoday")
                                                          : std::vector<std::pair<int, std::vector<std::string>>>{}) {
    const std::string where = todayFile.string() + ":" + std::to_string(line) + ": ";
    if (fields.size() != 2 || fields[1].empty()) throw std::runtime_error(where + "expected 2 tab-separated fields");
    if (!today.emplace(fields[0], fields[1]).second) throw std::runtime_error(where + fields[0] + " is listed twice");
  }

  std::vector<StressShader> shaders;
  std::set<std::string> listed;
  for (const auto& [line, fields] : readTable(expectedFile, "path\texpected\trubric\tstyle\tmistakes")) {
    const std::string where = expectedFile.string() + ":" + std::to_string(line) + ": ";
    if (fields.size() != 5) throw std::runtime_error(where + "expected 5 tab-separated fields");
    StressShader s;
    s.path = fields[0];
    if (fields[1] != "correct" && fields[1] != "faulty" && fields[1] != "names-disagree")
      throw std::runtime_error(where + "the second field must be 'correct', 'faulty' or 'names-disagree', not '" +
                               fields[1] + "'");
    s.correct = fields[1] == "correct";
    s.namesDisagree = fields[1] == "names-disagree";
    s.rubric = fields[2];
    s.style = fields[3];
    s.mistakes = fields[4];
    if (s.style.empty()) throw std::runtime_error(where + "no style");
    if (s.correct != s.mistakes.empty())
      throw std::runtime_error(where + (s.correct ? "a correct shader has no mistakes" : "a faulty shader names its mistakes"));
    if (!fs::is_regular_file(folder / s.path)) throw std::runtime_error(where + s.path + " does not exist");
    if (!listed.insert(s.path).second) throw std::runtime_error(where + s.path + " is listed twice");
    const auto program = programs.find(s.path);
    if (program == programs.end()) throw std::runtime_error(where + s.path + " has no row in programs.tsv");
    s.program = program->second;
    programs.erase(program);
    if (const auto note = today.find(s.path); note != today.end()) {
      s.today = note->second;
      today.erase(note);
    }
    shaders.push_back(std::move(s));
  }
  if (!programs.empty()) throw std::runtime_error(programsFile.string() + ": " + programs.begin()->first + " is not in expected.tsv");
  if (!today.empty()) throw std::runtime_error(todayFile.string() + ": " + today.begin()->first + " is not in expected.tsv");

  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".vert") continue;
    const std::string relative = fs::relative(entry.path(), folder).generic_string();
    if (!listed.count(relative)) throw std::runtime_error(expectedFile.string() + ": " + relative + " has no row");
  }
  return shaders;
}

std::string testNameOf(const StressShader& shader) {
  std::string name = shader.path;
  if (name.size() > 5 && name.ends_with(".vert")) name.resize(name.size() - 5);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace grader::stress
