// `grader grade` on a whole class, as an instructor runs it: killed and resumed, sharded and merged, a Moodle
// archive, hostile shaders among correct ones. Each test asserts on the files the instructor imports.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/e2e/cli_runner.h"
#include "tests/intake/archive_builder.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using intake::fixtures::readFile;
using testing::HasSubstr;

const fs::path kSamples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";

std::size_t lineCount(const fs::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) lines += line.empty() ? 0 : 1;
  return lines;
}

/// A class of twelve sample students, graded once without interruption for the others to compare with.
class BatchRun : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root = new intake::fixtures::TempFolder("batch-e2e");
    fs::create_directories(classFolder());
    const std::vector<std::string> students = {
        "alba-phong-skeleton", "bernat-phong-compact", "carla-phong-constants", "eva-compile-error",
        "fault-l-is-light-position", "fault-no-ambient", "ferran-normal-matrix-no-inverse", "gina-l-not-normalised",
        "hugo-light-not-in-eye-space", "irene-l-reversed", "jordi-no-projection", "style-transpose-inverse"};
    for (const std::string& s : students)
      fs::copy(kSamples / s, classFolder() / s, fs::copy_options::recursive);
    wholeRun = new CliRun(runGrader("grade " + shellQuote(classFolder().string()) + " -q --out " +
                                    shellQuote(out("whole").string())));
  }
  static void TearDownTestSuite() {
    delete wholeRun;
    delete root;
  }
  static fs::path classFolder() { return root->path() / "class"; }
  static fs::path out(const std::string& name) { return root->path() / name; }
  static std::string grade(const std::string& outName, const std::string& more = "") {
    return "grade " + shellQuote(classFolder().string()) + " -q --out " + shellQuote(out(outName).string()) + " " + more;
  }

  static intake::fixtures::TempFolder* root;
  static CliRun* wholeRun;
};
intake::fixtures::TempFolder* BatchRun::root = nullptr;
CliRun* BatchRun::wholeRun = nullptr;

TEST_F(BatchRun, AnUninterruptedRunWritesTheGradebookAndAReportPerStudent) {
  ASSERT_EQ(wholeRun->exitCode, 0) << wholeRun->err;
  const std::string gradebook = readFile(out("whole") / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("Identifier,\"Full name\",Grade,\"Maximum grade\",\"Last modified "
                                   "(grade)\",\"Feedback comments\"\n"));
  EXPECT_THAT(gradebook,
              HasSubstr("\nferran-normal-matrix-no-inverse,ferran-normal-matrix-no-inverse,4.00,10.00,now,"));
  EXPECT_THAT(gradebook, HasSubstr("NormalMatrix without the inverse transpose"));
  EXPECT_EQ(lineCount(out("whole") / "gradebook.csv"), 13u);
  EXPECT_EQ(lineCount(out("whole") / "journal.jsonl"), 12u);
  EXPECT_THAT(readFile(out("whole") / "students" / "gina-l-not-normalised" / "report.txt"),
              HasSubstr("L is not normalised"));
  EXPECT_TRUE(fs::exists(out("whole") / "students" / "gina-l-not-normalised" / "report.json"));
  const std::string manifest = readFile(out("whole") / "run-manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"glslang\": \"12.0.0\""));
  EXPECT_THAT(manifest, HasSubstr("Mesa"));
  // The closing summary.
  EXPECT_THAT(wholeRun->out, HasSubstr("12 submissions: 4 passed, 8 failed, 0 could not be graded"));
  EXPECT_THAT(wholeRun->out, HasSubstr("most frequent mistakes:"));
  // The same mistakes by the error model's operator family, the first family first (ferran's NormalMatrix).
  EXPECT_THAT(wholeRun->out, HasSubstr("\nmistakes by family: normal-matrix "));
  // What varies from run to run is only in the manifest.
  EXPECT_THAT(readFile(out("whole") / "results.json"), testing::Not(HasSubstr("seconds")));
}

TEST_F(BatchRun, AKilledRunResumedEndsWithTheGradebookOfAnUninterruptedOne) {
  ASSERT_EQ(wholeRun->exitCode, 0);
  const std::string command = std::string(GRADER_EXE) + " " + grade("killed", "--workers 1") + " 2>/dev/null";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // SIGKILL as soon as three students are journaled: mid-run, mid-student most likely.
  const fs::path journal = out("killed") / "journal.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lineCount(journal) < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::size_t journaled = lineCount(journal);
  ASSERT_GE(journaled, 3u);
  ASSERT_LT(journaled, 12u) << "the run finished before it could be killed";
  EXPECT_FALSE(fs::exists(out("killed") / "gradebook.csv"));

  const CliRun resumed = runGrader(grade("killed", "--resume"));
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(readFile(out("killed") / "gradebook.csv"), readFile(out("whole") / "gradebook.csv"));
  EXPECT_EQ(readFile(out("killed") / "results.json"), readFile(out("whole") / "results.json"));
  EXPECT_EQ(readFile(out("killed") / "students" / "irene-l-reversed" / "report.json"),
            readFile(out("whole") / "students" / "irene-l-reversed" / "report.json"));
  // Nothing lost, nothing twice: one journal line per student.
  EXPECT_EQ(lineCount(journal), 12u);
  EXPECT_THAT(readFile(out("killed") / "run-manifest.json"), HasSubstr("\"resumed\": " + std::to_string(journaled)));
}

TEST_F(BatchRun, TheClassAsJsonOnStdoutIsItsResultsFile) {
  ASSERT_EQ(wholeRun->exitCode, 0);
  // Both read each student's result back from the journal, a student at a time.
  const CliRun asJson = runGrader(grade("json", "--format json --no-html"));
  ASSERT_EQ(asJson.exitCode, 0) << asJson.err;
  EXPECT_EQ(asJson.out, readFile(out("json") / "results.json"));
  const nlohmann::json parsed = nlohmann::json::parse(asJson.out);
  ASSERT_EQ(parsed.at("students").size(), 12u);
  EXPECT_TRUE(parsed.at("students").at(0).at("result").contains("verdict"));
}

TEST_F(BatchRun, ShardsMergedGiveTheGradebookOfAnUnshardedRun) {
  ASSERT_EQ(wholeRun->exitCode, 0);
  ASSERT_EQ(runGrader(grade("shard1", "--shard 1/2")).exitCode, 0);
  ASSERT_EQ(runGrader(grade("shard2", "--shard 2/2")).exitCode, 0);
  const std::size_t first = lineCount(out("shard1") / "journal.jsonl"), second = lineCount(out("shard2") / "journal.jsonl");
  EXPECT_GT(first, 0u);
  EXPECT_GT(second, 0u);
  EXPECT_EQ(first + second, 12u);

  const CliRun merged = runGrader("merge --out " + shellQuote(out("merged").string()) + " " +
                                  shellQuote(out("shard1").string()) + " " + shellQuote(out("shard2").string()));
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  EXPECT_THAT(merged.out, HasSubstr("merged 2 shards: 12 students"));
  EXPECT_EQ(readFile(out("merged") / "gradebook.csv"), readFile(out("whole") / "gradebook.csv"));
  EXPECT_EQ(readFile(out("merged") / "results.json"), readFile(out("whole") / "results.json"));
  EXPECT_TRUE(fs::exists(out("merged") / "students" / "alba-phong-skeleton" / "report.txt"));

  const CliRun incomplete =
      runGrader("merge --out " + shellQuote(out("half").string()) + " " + shellQuote(out("shard1").string()));
  EXPECT_EQ(incomplete.exitCode, 3);
  EXPECT_THAT(incomplete.err, HasSubstr("shards 2/2 are missing"));
  const CliRun twice = runGrader("merge --out " + shellQuote(out("twice").string()) + " " +
                                 shellQuote(out("shard1").string()) + " " + shellQuote(out("shard1").string()));
  EXPECT_EQ(twice.exitCode, 3);
  EXPECT_THAT(twice.err, HasSubstr("shard 1/2 is given twice"));
}

TEST(Batch, AMoodleArchiveIsGradedUnderItsParticipantsAndHostileEntriesAreRefused) {
  intake::fixtures::TempFolder dir("batch-moodle");
  const std::string correct = readFile(kSamples / "alba-phong-skeleton" / "Lab3-Illuminacio" / "shaders" /
                                       "basicLlumShader.vert");
  const std::string wrong = readFile(kSamples / "gina-l-not-normalised" / "Lab3-Illuminacio" / "shaders" /
                                     "basicLlumShader.vert");
  using intake::fixtures::file;
  intake::fixtures::writeArchive(
      dir.path() / "class.zip", intake::fixtures::ArchiveFormat::Zip,
      {file("Núria Vidal Roca_12345_assignsubmission_file_/Lab 3/shaders/basicLlumShader.vert", correct),
       file("Pau Soler_23456_assignsubmission_file_/shaders/basicLlumShader.vert", wrong),
       file("Pau Soler_23456_assignsubmission_file_/../../escape.vert", correct)});
  const CliRun run = runGrader("grade " + shellQuote((dir.path() / "class.zip").string()) + " -q --out " +
                               shellQuote((dir.path() / "out").string()));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::string gradebook = readFile(dir.path() / "out" / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 12345\",\"Núria Vidal Roca\",10.00,10.00,now,"));
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 23456\",\"Pau Soler\",4.00,10.00,now,"));
  EXPECT_THAT(readFile(dir.path() / "out" / "students" / "23456" / "report.txt"), HasSubstr("escape.vert"));
  EXPECT_FALSE(fs::exists(dir.path() / "escape.vert"));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "escape.vert"));
}

// Identical shaders (comments and spacing aside) are graded once: the student whose copy shared another's run
// gets exactly the report `grader check` gives them alone; a copy whose lines moved (a comment line added) is
// graded on its own, its lines its own.
TEST(Batch, IdenticalShadersAreGradedOnceAndEachStudentGetsTheirOwnReport) {
  intake::fixtures::TempFolder dir("batch-shared");
  const fs::path classFolder = dir.path() / "class";
  const fs::path shaderPath = fs::path("Lab3-Illuminacio") / "shaders" / "basicLlumShader.vert";
  const std::string original = readFile(kSamples / "gina-l-not-normalised" / shaderPath);
  std::string respaced = original;  // other comments, other spacing, the same code on every line
  const auto replace = [](std::string& text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace(respaced, "// Valors per als components que necessitem del focus de llum", "/* el focus */   ");
  replace(respaced, "    vec3 colRes = llumAmbient * matamb;", "\tvec3   colRes=llumAmbient * matamb;   ");
  replace(respaced, "uniform vec3 posFocus;  // en SCA", "uniform  vec3 posFocus;");
  const std::string shifted = "// Autora: Gina\n" + original;  // every line one further down
  fs::create_directories(classFolder);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"gina", original}, {"gina-respaced", respaced}, {"gina-shifted", shifted}}) {
    fs::copy(kSamples / "gina-l-not-normalised", classFolder / name, fs::copy_options::recursive);
    intake::fixtures::writeFile(classFolder / name / shaderPath, text);
  }
  const fs::path out = dir.path() / "out";
  const CliRun run = runGrader("grade " + shellQuote(classFolder.string()) + " --workers 2 --out " + shellQuote(out.string()));
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("1 submission had the shaders of another one (comments and spacing aside)"));
  const nlohmann::json manifest = nlohmann::json::parse(readFile(out / "run-manifest.json"));
  EXPECT_EQ(manifest.at("sharedRuns"), 1);
  for (const std::string name : {"gina", "gina-respaced", "gina-shifted"}) {
    SCOPED_TRACE(name);
    nlohmann::json graded = nlohmann::json::parse(readFile(out / "students" / name / "report.json"));
    const CliRun alone = runGrader("check --format json " + shellQuote((classFolder / name).string()));
    nlohmann::json checked = nlohmann::json::parse(alone.out);
    graded.erase("submission");
    checked.erase("submission");
    EXPECT_EQ(graded.dump(1), checked.dump(1));
  }
  // The shifted copy's mistake is pointed at on its own line, one below the original's.
  const auto faultLine = [&](const std::string& name) {
    return nlohmann::json::parse(readFile(out / "students" / name / "report.json")).at("diagnosis").dump();
  };
  EXPECT_NE(faultLine("gina"), faultLine("gina-shifted"));
}

TEST(Batch, HostileShadersInAClassGetTheirVerdictAndTheOthersAreGraded) {
  intake::fixtures::TempFolder dir("batch-hostile");
  const fs::path classFolder = dir.path() / "class";
  const std::string correct = readFile(kSamples / "alba-phong-skeleton" / "Lab3-Illuminacio" / "shaders" /
                                       "basicLlumShader.vert");
  const auto student = [&](const std::string& name, const std::string& shader) {
    intake::fixtures::writeFile(classFolder / name / "shaders" / "basicLlumShader.vert", shader);
  };
  std::string hang = correct;
  hang.insert(hang.find('{', hang.find("void main")) + 1,
              "\n  float big[100000];\n  for (int i = 0; i < 100000; ++i) big[i] = float(i);\n"
              "  if (big[99999] < 0.0) return;\n");
  std::string deep = "float(1)";
  for (int i = 0; i < 20000; ++i) deep += "+float(1)";
  std::string crash = correct;
  crash.insert(crash.find('{', crash.find("void main")) + 1, "\n  float deep = " + deep + ";\n  if (deep < 0.0) return;\n");
  student("a-correct", correct);
  student("b-hangs", hang);
  student("c-crashes-mesa", crash);
  student("d-empty", "");
  student("e-correct", correct);
  const auto start = std::chrono::steady_clock::now();
  const CliRun run = runGrader("grade " + shellQuote(classFolder.string()) + " --timeout 2 --workers 2 --out " +
                               shellQuote((dir.path() / "out").string()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.exitCode, 2) << run.err;  // some could not be graded
  EXPECT_LT(seconds, 240.0) << "the grader hung";  // a hang guard: b-hangs uses its 2 s budget twice
  const std::string gradebook = readFile(dir.path() / "out" / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\na-correct,a-correct,10.00,10.00,now,"));
  EXPECT_THAT(gradebook, HasSubstr("\ne-correct,e-correct,10.00,10.00,now,"));
  // Not graded: an empty grade and why, never a 0.
  EXPECT_THAT(gradebook,
              HasSubstr("\nb-hangs,b-hangs,,10.00,now,\"Not graded: your shader used more than 2 s of processor time"));
  EXPECT_THAT(run.out, HasSubstr("b-hangs                                  timed-out"));
  EXPECT_THAT(run.out, HasSubstr("c-crashes-mesa                           crashed"));
  EXPECT_THAT(run.out, HasSubstr("d-empty                                  invalid-shader"));
  EXPECT_THAT(readFile(dir.path() / "out" / "students" / "b-hangs" / "report.txt"),
              HasSubstr("used more than 2 s of processor time while the GL ran it (it was run twice, the second "
                        "time alone on an idle worker)"));
  EXPECT_THAT(readFile(dir.path() / "out" / "students" / "c-crashes-mesa" / "report.txt"),
              HasSubstr("the GL compiler crashed on your shader"));
  // Plain progress lines when stderr is not a terminal.
  EXPECT_THAT(run.err, HasSubstr("[5/5]"));
}

}  // namespace
}  // namespace grader::e2e
