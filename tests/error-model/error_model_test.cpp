// The error model's set through the real CLI: `grader check SHADER --format json` with the default rubric for
// every row of expected.tsv, one test per shader. Each shader holds a mistake (or two) outside the hand-written
// catalogue, written into one of three styles of correct shader (the lab's skeleton, the newer skeleton with
// Ambient()/Difus()/Especular(), the lighting inline in main). expected.tsv says what the diagnosis must be:
//   fault-a+fault-b   the first explanation is exactly these faults;
//   fault-a|fault-b   these explanations (each one fault, or faults joined by +) give the same outputs: the
//                     diagnosis lists exactly these; the line is that of the first, the mistake the shader holds;
//   localised:TERM    no fault of the model explains it, and the report says the TERM term is what is wrong;
// and the line the pointer must be on ("-": no pointer at all, since the mistake has no line of its own).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "tests/e2e/cli_runner.h"

namespace grader::errormodel {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Case {
  std::string path;      ///< relative to tests/error-model
  std::string expected;  ///< as in expected.tsv
  std::string line;      ///< a line number or "-"
  std::string mistake;   ///< a few words
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.path; }

fs::path folder() { return fs::path(GRADER_SOURCE_DIR) / "tests" / "error-model"; }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, separator)) out.push_back(field);
  return out;
}

std::vector<Case> cases() {
  std::ifstream in(folder() / "expected.tsv");
  std::vector<Case> out;
  std::string row;
  std::getline(in, row);  // the header
  while (std::getline(in, row)) {
    if (row.empty()) continue;
    const std::vector<std::string> f = split(row, '\t');
    if (f.size() != 4) throw std::runtime_error("tests/error-model/expected.tsv: a row without 4 fields: " + row);
    out.push_back({f[0], f[1], f[2], f[3]});
  }
  return out;
}

/// The fault ids of one explanation, sorted.
std::set<std::string> idsOf(const json& match) {
  std::set<std::string> ids;
  for (const json& f : match.at("faults")) ids.insert(f.at("id").get<std::string>());
  return ids;
}

std::string text(const std::set<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : "+") + id;
  return out;
}

/// Every explanation of colour and position, "a+b | c" per output.
std::string explanations(const json& diagnosis) {
  std::string out;
  for (const char* output : {"colour", "position"}) {
    const json& d = diagnosis.at(output);
    out += std::string(" ") + output + ": ";
    if (d.at("correct").get<bool>()) out += "correct";
    else if (!d.at("explained").get<bool>()) out += "unexplained " + d.value("localisation", json()).dump();
    for (const json& m : d.at("matches")) {
      out += "{";
      for (const json& f : m.at("faults"))
        out += " " + f.at("id").get<std::string>() + (f.at("line").is_null() ? "" : ":" + f.at("line").dump());
      out += " }";
    }
  }
  return out;
}

class ErrorModelSet : public testing::TestWithParam<Case> {};

TEST_P(ErrorModelSet, IsDiagnosedAndPointedAt) {
  const Case& c = GetParam();
  const e2e::CliRun run =
      e2e::runGrader("check " + e2e::shellQuote((folder() / c.path).string()) + " --format json");
  const json report = json::parse(run.out, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "exit " << run.exitCode << ":\n" << run.out.substr(0, 2000) << run.err;
  ASSERT_TRUE(report.value("graded", false)) << c.path << " was not graded:\n" << run.out.substr(0, 2000);
  EXPECT_LT(report.at("points").get<double>(), report.at("maxPoints").get<double>()) << c.path << " lost no point";
  ASSERT_TRUE(report.contains("diagnosis") && !report.at("diagnosis").is_null()) << run.out.substr(0, 2000);
  const json& diagnosis = report.at("diagnosis");
  const std::string got = explanations(diagnosis);
  RecordProperty("diagnosis", got);

  if (c.expected.starts_with("localised:")) {
    const std::string term = c.expected.substr(std::string("localised:").size());
    const json& colour = diagnosis.at("colour");
    EXPECT_FALSE(colour.at("explained").get<bool>()) << c.path << " (" << c.mistake << ") is outside the model, but got" << got;
    ASSERT_TRUE(colour.contains("localisation") && colour.at("localisation").is_object()) << c.path << " got" << got;
    std::set<std::string> terms;
    for (const json& t : colour.at("localisation").at("terms")) terms.insert(t.at("term").get<std::string>());
    EXPECT_EQ(terms, std::set<std::string>{term}) << c.path << " (" << c.mistake << ") got" << got;
    EXPECT_FALSE(colour.at("localisation").value("text", "").empty()) << c.path;
    return;
  }

  // Which output the expected faults change: gl_Position's faults are position-*.
  const bool position = c.expected.starts_with("position-");
  const json& output = diagnosis.at(position ? "position" : "colour");
  ASSERT_TRUE(output.at("explained").get<bool>()) << c.path << " (" << c.mistake << ") must be " << c.expected << ", got" << got;
  const json& matches = output.at("matches");
  // The explanation that holds the asserted line, and its fault whose line it is: the last of the first set.
  const std::vector<std::string> alternatives = split(c.expected, '|');
  const std::vector<std::string> first = split(alternatives.front(), '+');
  const std::string pointed = first.back();
  const json* explanation = &matches.front();
  if (alternatives.size() > 1) {
    // Explanations that give the same outputs: exactly these are listed.
    std::set<std::string> want, found;
    for (const std::string& a : alternatives) {
      const std::vector<std::string> ids = split(a, '+');
      want.insert(text({ids.begin(), ids.end()}));
    }
    for (const json& m : matches) {
      found.insert(text(idsOf(m)));
      if (idsOf(m) == std::set<std::string>(first.begin(), first.end())) explanation = &m;
    }
    EXPECT_EQ(found, want) << c.path << " (" << c.mistake << ") got" << got;
  } else {
    EXPECT_EQ(text(idsOf(matches.front())), text({first.begin(), first.end()}))
        << c.path << " (" << c.mistake << ") got" << got;
  }
  for (const json& f : explanation->at("faults")) {
    if (f.at("id").get<std::string>() != pointed) continue;
    if (c.line == "-") EXPECT_TRUE(f.at("line").is_null()) << c.path << ": " << pointed << " has no line, but got" << got;
    else EXPECT_EQ(f.at("line").dump(), c.line) << c.path << ": " << pointed << " is on line " << c.line << "; got" << got;
  }
}

std::string nameOf(const testing::TestParamInfo<Case>& info) {
  std::string name = fs::path(info.param.path).stem().string();
  std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(ErrorModel, ErrorModelSet, testing::ValuesIn(cases()), nameOf);

// The correct shaders every case was written from (source/, by source/generate.py) get full marks: each case's
// mistake is the one written into it, and nothing else.
TEST(ErrorModelSources, AreCorrect) {
  for (const fs::directory_entry& e : fs::directory_iterator(folder() / "source")) {
    if (e.path().extension() != ".vert") continue;
    const e2e::CliRun run = e2e::runGrader("check " + e2e::shellQuote(e.path().string()) + " --format json");
    const json report = json::parse(run.out, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << e.path() << ": " << run.out.substr(0, 2000) << run.err;
    EXPECT_EQ(report.value("verdict", ""), "passed") << e.path();
    EXPECT_EQ(report.value("points", -1.0), report.value("maxPoints", -2.0)) << e.path();
  }
}

// The set's shape as issue 12 asks for it: at least 40 shaders with mistakes outside the catalogue, each file
// listed once, every file listed.
TEST(ErrorModelSetShape, HoldsFortyShadersEachListedOnce) {
  std::set<std::string> listed;
  std::size_t outsideTheModel = 0;
  for (const Case& c : cases()) {
    EXPECT_TRUE(listed.insert(c.path).second) << c.path << " is listed twice";
    EXPECT_TRUE(fs::exists(folder() / c.path)) << c.path << " is missing";
    outsideTheModel += c.expected.starts_with("localised:") ? 1 : 0;
  }
  for (const fs::directory_entry& e : fs::directory_iterator(folder() / "shaders"))
    EXPECT_TRUE(listed.count("shaders/" + e.path().filename().string())) << e.path() << " is not in expected.tsv";
  EXPECT_GE(listed.size() - outsideTheModel, 40u);
}

}  // namespace
}  // namespace grader::errormodel
