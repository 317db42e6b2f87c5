// `grader grade` where the instructor's input, the machine or a second run goes wrong (issue 13): none of it may
// become a student's grade. Each test goes through the real CLI and asserts on what the instructor imports and
// reads. Permission cases run the grader as nobody when the test runs as root (tests/e2e/grader_process.h).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "grader/core/file_name.h"
#include "tests/e2e/cli_runner.h"
#include "tests/e2e/grader_process.h"
#include "tests/intake/archive_builder.h"
#include "tests/unprivileged.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using intake::fixtures::readFile;
using intake::fixtures::writeFile;
using testing::HasSubstr;
using testing::Not;

const fs::path kSamples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";
constexpr auto kHangGuard = std::chrono::seconds(600);  // far above any run here: only a hung grader reaches it

std::string sampleShader(const std::string& sample) {
  return readFile(kSamples / sample / "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert");
}
const std::string& correctShader() {
  static const std::string text = sampleShader("alba-phong-skeleton");
  return text;
}
const std::string& wrongShader() {  // 4/10: L not normalised
  static const std::string text = sampleShader("gina-l-not-normalised");
  return text;
}

/// A student folder laid out like the lab's project, with `shader` as its vertex shader.
void student(const fs::path& folder, const std::string& shader) {
  writeFile(folder / "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert", shader);
}

std::string gradebookRow(const std::string& gradebook, const std::string& identifier) {
  const std::size_t at = gradebook.find("\n" + identifier + ",");
  if (at == std::string::npos) return "";
  return gradebook.substr(at + 1, gradebook.find("\n", at + 1) - at - 1);
}

/// The value of a number field of run-manifest.json.
long manifestNumber(const fs::path& out, const std::string& field) {
  const std::string manifest = readFile(out / "run-manifest.json");
  std::smatch match;
  if (!std::regex_search(manifest, match, std::regex("\"" + field + "\": ([0-9]+)"))) return -1;
  return std::stol(match[1]);
}

/// Every test gets a fresh folder that nobody may enter (the grader may run as nobody).
class OutsideFaults : public testing::Test {
 protected:
  OutsideFaults() : temp_("outside-faults") {
    fs::permissions(temp_.path(), fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  }
  const fs::path& root() const { return temp_.path(); }
  fs::path classFolder() const { return root() / "class"; }
  fs::path out(const std::string& name = "out") const { return root() / name; }
  static std::string grade(const fs::path& input, const fs::path& out, const std::string& more = "") {
    return "grade " + shellQuote(input.string()) + " -q --no-html --out " + shellQuote(out.string()) + " " + more;
  }

 private:
  intake::fixtures::TempFolder temp_;
};

// --- 1. Two runs into one folder ------------------------------------------------------------------------------

TEST_F(OutsideFaults, ASecondRunIntoTheSameFolderIsRefusedNamingTheFirstAndTheFirstGradesEveryone) {
  const GraderCommand grader(false);
  for (const char* name : {"a", "b", "c", "d", "e", "f"}) student(classFolder() / name, name[0] < 'd' ? correctShader() : wrongShader());
  const CliRun reference = grader.run(grade(classFolder(), out("reference")));
  ASSERT_EQ(reference.exitCode, 0) << reference.err;

  BackgroundRun first(grader, grade(classFolder(), out(), "--workers 1"), root() / "first.err");
  // Once the first holds the folder's lock (it writes its pid into the lock file).
  const std::string pid = std::to_string(first.pid());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (readFile(out() / ".grader.lock") != pid + "\n" && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const CliRun second = grader.run(grade(classFolder(), out()));
  const bool firstStillRan = first.running();
  EXPECT_EQ(first.wait(kHangGuard), 0) << readFile(root() / "first.err");
  ASSERT_TRUE(firstStillRan) << "the first run ended before the second began: the test proves nothing";
  EXPECT_EQ(second.exitCode, 2);
  EXPECT_THAT(second.err, HasSubstr("another grader run (pid " + pid + ") is using the output folder " + out().string()));
  EXPECT_THAT(second.err, HasSubstr("wait for it to finish, or give this run another --out"));
  EXPECT_EQ(readFile(out() / "gradebook.csv"), readFile(out("reference") / "gradebook.csv"));
}

// --- 2. Links planted in the output folder ---------------------------------------------------------------------

TEST_F(OutsideFaults, LinksPlantedInTheOutputFolderAreNeverFollowed) {
  const GraderCommand grader(false);
  student(classFolder() / "anna", correctShader());
  const fs::path victim = root() / "victim.txt";
  writeFile(victim, "precious\n");
  const fs::path elsewhere = root() / "elsewhere";
  writeFile(elsewhere / "keep.txt", "kept\n");

  fs::create_directories(out("journal-link"));
  fs::create_symlink(victim, out("journal-link") / "journal.jsonl");
  const CliRun journal = grader.run(grade(classFolder(), out("journal-link")));
  EXPECT_EQ(journal.exitCode, 2);
  EXPECT_THAT(journal.err, HasSubstr((out("journal-link") / "journal.jsonl").string() + " is a symbolic link"));

  for (const char* folder : {"students", "intake"}) {
    fs::create_directories(out(folder));
    fs::create_directory_symlink(elsewhere, out(folder) / folder);
    const CliRun run = grader.run(grade(classFolder(), out(folder)));
    EXPECT_EQ(run.exitCode, 2) << folder;
    EXPECT_THAT(run.err, HasSubstr((out(folder) / folder).string() + " is a symbolic link")) << folder;
  }

  fs::create_directories(out("file-links"));
  for (const char* file : {"gradebook.csv", "results.json", "run-manifest.json"})
    fs::create_symlink(victim, out("file-links") / file);
  const CliRun files = grader.run(grade(classFolder(), out("file-links")));
  EXPECT_EQ(files.exitCode, 0) << files.err;
  EXPECT_FALSE(fs::is_symlink(out("file-links") / "gradebook.csv")) << "the link is replaced, not written through";
  EXPECT_THAT(readFile(out("file-links") / "gradebook.csv"), HasSubstr("\nanna,anna,10.00,10.00,"));

  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_EQ(intake::fixtures::listTree(elsewhere), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(readFile(elsewhere / "keep.txt"), "kept\n");
}

// --- 3. Unreadable parts of the input -------------------------------------------------------------------------

TEST_F(OutsideFaults, UnreadablePartsAreTheInstructorsToFixNotTheStudentsZero) {
  const GraderCommand grader(true);
  student(classFolder() / "anna", correctShader());
  writeFile(classFolder() / "anna" / "old" / "basicLlumShader.vert", wrongShader());  // stale: never graded instead
  student(classFolder() / "bernat", correctShader());
  intake::fixtures::writeArchive(classFolder() / "carla.zip", intake::fixtures::ArchiveFormat::Zip,
                                 {intake::fixtures::file("shaders/basicLlumShader.vert", correctShader())});
  student(classFolder() / "dani", correctShader());
  testing_support::handOver(root());
  const std::vector<fs::path> revoked = {classFolder() / "anna" / "Lab3-Illuminacio" / "shaders",
                                         classFolder() / "bernat", classFolder() / "carla.zip"};
  for (const fs::path& path : revoked) fs::permissions(path, fs::perms::none);

  const CliRun run = grader.run(grade(classFolder(), out()));
  EXPECT_EQ(run.exitCode, 2) << run.err;
  const std::string gradebook = readFile(out() / "gradebook.csv");
  EXPECT_THAT(gradebookRow(gradebook, "dani"), testing::StartsWith("dani,dani,10.00,10.00,"));
  for (const char* id : {"anna", "bernat", "carla"}) {
    EXPECT_THAT(gradebookRow(gradebook, id), testing::StartsWith(std::string(id) + "," + id + ",,10.00,"))
        << "an empty grade, never a zero:\n" << gradebook;
  }
  // The instructor is told what to fix, by name; the student that it is not their work.
  EXPECT_THAT(run.out, HasSubstr("needs your attention (3):"));
  EXPECT_THAT(run.out, HasSubstr("anna: cannot read " + revoked[0].string() + " (Permission denied)"));
  EXPECT_THAT(run.out, HasSubstr("bernat: cannot read " + revoked[1].string() + " (Permission denied)"));
  EXPECT_THAT(run.out, HasSubstr("carla: cannot read " + revoked[2].string() + " (Permission denied)"));
  EXPECT_THAT(run.out, HasSubstr("then run the same command with --resume: only these are graded again"));
  const std::string anna = readFile(out() / "students" / "anna" / "report.txt");
  EXPECT_THAT(anna, HasSubstr("the grader could not read your submission: this is a problem of the grading "
                              "machine, not of your work, and it will be graded again"));
  EXPECT_THAT(anna, Not(HasSubstr("4 / 10")));
  EXPECT_THAT(anna, Not(HasSubstr(root().string()))) << "no path of the grading machine for the student";

  for (const fs::path& path : revoked)
    fs::permissions(path, fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  const CliRun resumed = grader.run(grade(classFolder(), out(), "--resume"));
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(manifestNumber(out(), "resumed"), 1) << "only dani was taken from the journal";
  const std::string after = readFile(out() / "gradebook.csv");
  for (const char* id : {"anna", "bernat", "carla", "dani"})
    EXPECT_THAT(gradebookRow(after, id), testing::StartsWith(std::string(id) + "," + id + ",10.00,10.00,")) << after;
}

TEST_F(OutsideFaults, AnUnreadableFragmentShaderIsTheInstructorsToFixNotTheStudentsZero) {
  // The fragment path reads a second file: the worker cannot, and says only "cannot read"; whose doing that is
  // comes from the file's permissions, as for the vertex shader.
  const GraderCommand grader(true);
  const fs::path source = GRADER_SOURCE_DIR;
  const fs::path shaders = classFolder() / "anna" / "shaders";
  writeFile(shaders / "basicLlumShader.vert", readFile(source / "reference/phong-fragment.vert"));
  writeFile(shaders / "basicLlumShader.frag", readFile(source / "reference/phong-fragment.frag"));
  testing_support::handOver(root());
  fs::permissions(shaders / "basicLlumShader.frag", fs::perms::none);
  const std::string rubric = shellQuote((source / "rubrics/lab-3.2-fragment.toml").string());
  const CliRun run = grader.run(grade(classFolder(), out(), "--rubric " + rubric));
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_THAT(gradebookRow(readFile(out() / "gradebook.csv"), "anna"), testing::StartsWith("anna,anna,,10.00,"))
      << "an empty grade, never a zero";
  EXPECT_THAT(run.out, HasSubstr("cannot read " + (shaders / "basicLlumShader.frag").string() + " (Permission denied)"));
  const std::string report = readFile(out() / "students" / "anna" / "report.txt");
  EXPECT_THAT(report, HasSubstr("the grader could not read your shader shaders/basicLlumShader.frag"));
}

// --- 5. A worker killed from outside -------------------------------------------------------------------------

TEST_F(OutsideFaults, AWorkerKilledFromOutsideIsNotTheStudentsCrash) {
  const GraderCommand grader(false);
  student(classFolder() / "a-correct", correctShader());
  // Busy in the GL for many seconds of processor time (a local array of 100000 floats): long enough to be killed
  // while it runs, as the kernel's out-of-memory killer would.
  student(classFolder() / "b-busy",
          readFile(fs::path(GRADER_SOURCE_DIR) / "tests" / "hostile" / "cases" / "big-local-array.vert"));
  BackgroundRun run(grader, grade(classFolder(), out(), "--workers 1 --timeout 120"), root() / "run.err");
  std::set<pid_t> killed;
  // SIGKILL any worker of the run that has used 2 s of processor time: only b-busy's does.
  while (run.running()) {
    for (const pid_t worker : childrenNamed(run.pid(), "grader-worker")) {
      if (!killed.count(worker) && processorSeconds(worker) >= 2.0 && ::kill(worker, SIGKILL) == 0) killed.insert(worker);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(run.wait(kHangGuard), 2) << readFile(root() / "run.err");
  EXPECT_EQ(killed.size(), 2u) << "killed once, retried alone at the end, killed again";
  const std::string gradebook = readFile(out() / "gradebook.csv");
  EXPECT_THAT(gradebookRow(gradebook, "a-correct"), testing::StartsWith("a-correct,a-correct,10.00,10.00,"));
  EXPECT_THAT(gradebookRow(gradebook, "b-busy"), testing::StartsWith("b-busy,b-busy,,10.00,")) << gradebook;
  const std::string report = readFile(out() / "students" / "b-busy" / "report.txt");
  EXPECT_THAT(report, HasSubstr("verdict: internal-error: the grading machine stopped the grader while it ran your "
                                "shader: this is not a problem of your shader, and it will be graded again"));
  EXPECT_THAT(report, Not(HasSubstr("crashed")));
  const std::string results = readFile(out() / "results.json");
  EXPECT_THAT(results, HasSubstr("the worker grading this submission was ended from outside by Killed (signal 9) "
                                 "while the GL ran it; the grader sends no such signal"));
  EXPECT_THAT(results, HasSubstr("(it was run twice, the second time alone on an idle worker)"));
}

// --- 6. The journal key holds every option that changes a grade or a report -----------------------------------

TEST_F(OutsideFaults, AResumeWithOtherOptionsGradesAgainAsAFreshRunWould) {
  const GraderCommand grader(false);
  student(classFolder() / "anna", correctShader());
  student(classFolder() / "bernat", wrongShader());
  ASSERT_EQ(grader.run(grade(classFolder(), out())).exitCode, 0);
  ASSERT_EQ(grader.run(grade(classFolder(), out("fresh-ca"), "--lang ca")).exitCode, 0);

  ASSERT_EQ(grader.run(grade(classFolder(), out(), "--resume --lang ca")).exitCode, 0);
  EXPECT_EQ(manifestNumber(out(), "resumed"), 0) << "another language: every report is written again";
  EXPECT_EQ(readFile(out() / "gradebook.csv"), readFile(out("fresh-ca") / "gradebook.csv"));
  ASSERT_EQ(grader.run(grade(classFolder(), out(), "--resume --lang ca")).exitCode, 0);
  EXPECT_EQ(manifestNumber(out(), "resumed"), 2);
  // Each other option: nothing taken from the journal, and the outputs a fresh run with it gives.
  for (const std::string option : {"--timeout 30", "--memory-mib 1024"}) {
    ASSERT_EQ(grader.run(grade(classFolder(), out(), "--resume --lang ca " + option)).exitCode, 0) << option;
    EXPECT_EQ(manifestNumber(out(), "resumed"), 0) << option;
    ASSERT_EQ(grader.run(grade(classFolder(), out("fresh"), "--lang ca " + option)).exitCode, 0) << option;
    EXPECT_EQ(readFile(out() / "gradebook.csv"), readFile(out("fresh") / "gradebook.csv")) << option;
    EXPECT_EQ(readFile(out() / "results.json"), readFile(out("fresh") / "results.json")) << option;
  }
  const auto withHtml = [&](const fs::path& folder) {
    return "grade " + shellQuote(classFolder().string()) + " -q --lang ca --out " + shellQuote(folder.string());
  };
  ASSERT_EQ(grader.run(withHtml(out()) + " --resume").exitCode, 0);
  EXPECT_EQ(manifestNumber(out(), "resumed"), 0) << "report.html is written: a report changes";
  EXPECT_TRUE(fs::exists(out() / "students" / "anna" / "report.html"));
  ASSERT_EQ(grader.run(withHtml(out("fresh"))).exitCode, 0);
  EXPECT_EQ(readFile(out() / "results.json"), readFile(out("fresh") / "results.json"));
  EXPECT_THAT(readFile(out() / "run-manifest.json"),
              HasSubstr("\"options\": \"timeout=20 memory-mib=2048 lang=ca html=yes\""));
}

// --- 8. Earlier outputs are not students ---------------------------------------------------------------------

TEST_F(OutsideFaults, AnOutputFolderInsideTheInputOrHoldingItIsRefused) {
  const GraderCommand grader(false);
  student(classFolder() / "anna", correctShader());
  for (const fs::path& bad : {classFolder(), classFolder() / "grader-results"}) {
    const CliRun run = grader.run(grade(classFolder(), bad));
    EXPECT_EQ(run.exitCode, 3) << bad;
    EXPECT_THAT(run.err, HasSubstr("the grader would take its own outputs for a student's submission")) << bad;
    EXPECT_THAT(run.err, HasSubstr("hint: give --out a folder outside the input, e.g. --out " +
                                   (fs::canonical(root()) / "grader-results").string()));
    EXPECT_FALSE(fs::exists(classFolder() / "grader-results"));
  }
  const CliRun holding = grader.run(grade(classFolder(), root()));
  EXPECT_EQ(holding.exitCode, 3);
  EXPECT_THAT(holding.err, HasSubstr("the input " + classFolder().string() + " is inside the output folder"));

  // An earlier run's outputs copied into the class are left out, not graded as a student.
  ASSERT_EQ(grader.run(grade(classFolder(), out())).exitCode, 0);
  fs::copy(out(), classFolder() / "old-results", fs::copy_options::recursive);
  const CliRun again = grader.run(grade(classFolder(), out("second")));
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("skipped 'old-results': it holds"));
  EXPECT_EQ(readFile(out("second") / "gradebook.csv"), readFile(out() / "gradebook.csv"));
}

// --- 9, 10, 11. Identities ------------------------------------------------------------------------------------

TEST_F(OutsideFaults, TwoStudentsWithOneParticipantNumberAreEachGradedOnTheirOwnFilesAndKeptOutOfTheGradebook) {
  const GraderCommand grader(false);
  student(classFolder() / "Anna Puig_123_assignsubmission_file_", correctShader());
  student(classFolder() / "Bernat Soler_123_assignsubmission_file_", wrongShader());
  student(classFolder() / "Carla Mas_124_assignsubmission_file_", correctShader());
  const CliRun run = grader.run(grade(classFolder(), out()));
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_THAT(readFile(out() / "students" / "123" / "report.txt"), HasSubstr("verdict: passed"));
  EXPECT_THAT(readFile(out() / "students" / "123-2" / "report.txt"), HasSubstr("L is not normalised"));
  const std::string gradebook = readFile(out() / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 123\",\"Anna Puig\",,10.00,"));
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 123\",\"Bernat Soler\",,10.00,"));
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 124\",\"Carla Mas\",10.00,10.00,"));
  EXPECT_THAT(run.out, HasSubstr("123: participant number 123 is on 2 students of the download ('Anna Puig' and "
                                 "'Bernat Soler')"));
}

TEST_F(OutsideFaults, NamesThatCollideOnceMadeSafeOrAreTooLongGetFoldersOfTheirOwn) {
  const GraderCommand grader(false);
  student(classFolder() / "eva\\x", correctShader());
  student(classFolder() / "eva_x", wrongShader());
  const std::string longName(200, 'l');
  student(classFolder() / longName, correctShader());
  const CliRun run = grader.run(grade(classFolder(), out()));
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_THAT(readFile(out() / "students" / "eva_x" / "report.txt"), HasSubstr("L is not normalised"));
  EXPECT_THAT(readFile(out() / "students" / safeFileName("eva\\x") / "report.txt"), HasSubstr("verdict: passed"));
  EXPECT_THAT(readFile(out() / "students" / safeFileName(longName) / "report.txt"), HasSubstr("verdict: passed"));
  EXPECT_THAT(run.out, HasSubstr("report folders not named as their student (the id is not a safe folder name):\n"
                                 "  eva\\x: students/" + safeFileName("eva\\x") + "/\n"));
  EXPECT_THAT(readFile(out() / "gradebook.csv"), HasSubstr("\n" + longName + "," + longName + ",10.00,10.00,"));
}

// --- 12. The class's room on disk ------------------------------------------------------------------------------

TEST_F(OutsideFaults, TheClassLimitLeavesStudentsUngradedNotRefusedAndIntakeCopiesGo) {
  const GraderCommand grader(false);
  fs::create_directories(classFolder());
  for (const char* name : {"anna.zip", "bernat.zip"}) {
    intake::fixtures::writeArchive(
        classFolder() / name, intake::fixtures::ArchiveFormat::Zip,
        {intake::fixtures::file("shaders/basicLlumShader.vert", correctShader()),
         intake::fixtures::file("video.bin", intake::fixtures::randomBytes(700 << 10))});
  }
  const CliRun limited = grader.run(grade(classFolder(), out(), "--max-class-mib 1"));
  EXPECT_EQ(limited.exitCode, 2);
  EXPECT_THAT(limited.out, HasSubstr("bernat: the class's unpacked files reached the class limit of 1 MiB "
                                     "(--max-class-mib)"));
  EXPECT_THAT(gradebookRow(readFile(out() / "gradebook.csv"), "bernat"), testing::StartsWith("bernat,bernat,,10.00,"));
  EXPECT_TRUE(fs::is_empty(out() / "intake")) << "the copy of a graded student is removed once journaled";

  const CliRun resumed = grader.run(grade(classFolder(), out(), "--resume --max-class-mib 8 --keep-intake"));
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_THAT(gradebookRow(readFile(out() / "gradebook.csv"), "bernat"), testing::StartsWith("bernat,bernat,10.00,10.00,"));
  EXPECT_TRUE(fs::exists(out() / "intake" / "bernat" / "shaders" / "basicLlumShader.vert")) << "--keep-intake";
}

// --- 14. Names that are not UTF-8 ----------------------------------------------------------------------------

TEST_F(OutsideFaults, ANameThatIsNotUtf8GivesTheSameBytesFromTheJournalAsFromARun) {
  const GraderCommand grader(false);
  student(classFolder() / "Jos\xe9 Puig_12345_assignsubmission_file_", correctShader());
  writeFile(classFolder() / "Jos\xe9 Puig_12345_assignsubmission_file_" / "notes \xe9t\xe9.zip", "not a zip");
  student(classFolder() / "Anna Vidal_23456_assignsubmission_file_", wrongShader());
  ASSERT_EQ(grader.run(grade(classFolder(), out())).exitCode, 0);
  const std::string gradebook = readFile(out() / "gradebook.csv"), results = readFile(out() / "results.json");
  EXPECT_THAT(gradebook, HasSubstr("\n\"Participant 12345\",\"Jos\xEF\xBF\xBD Puig\",10.00,10.00,"));
  fs::remove(out() / "gradebook.csv");
  fs::remove(out() / "results.json");
  ASSERT_EQ(grader.run(grade(classFolder(), out(), "--resume")).exitCode, 0);
  EXPECT_EQ(manifestNumber(out(), "resumed"), 2);
  EXPECT_EQ(readFile(out() / "gradebook.csv"), gradebook);
  EXPECT_EQ(readFile(out() / "results.json"), results);
}

// --- 15. Stale files -----------------------------------------------------------------------------------------

TEST_F(OutsideFaults, AnEarlierRunLeavesNoStaleReports) {
  const GraderCommand grader(false);
  student(classFolder() / "anna", correctShader());
  student(classFolder() / "bernat", wrongShader());
  const std::string withHtml = "grade " + shellQuote(classFolder().string()) + " -q --out " + shellQuote(out().string());
  ASSERT_EQ(grader.run(withHtml).exitCode, 0);
  ASSERT_TRUE(fs::exists(out() / "students" / "anna" / "report.html"));
  fs::remove_all(classFolder() / "bernat");  // left the class
  ASSERT_EQ(grader.run(grade(classFolder(), out())).exitCode, 0);
  EXPECT_FALSE(fs::exists(out() / "students" / "anna" / "report.html")) << "no 10/10 page beside a new report";
  EXPECT_TRUE(fs::exists(out() / "students" / "anna" / "report.txt"));
  EXPECT_FALSE(fs::exists(out() / "students" / "bernat"));
}

// --- 16. Numbers ---------------------------------------------------------------------------------------------

TEST_F(OutsideFaults, EveryNumberOptionRejectsNanAndInfinity) {
  const GraderCommand grader(false);
  student(classFolder() / "anna", correctShader());
  for (const std::string option : {"--max-submission-mib", "--max-class-mib", "--timeout", "--memory-mib"}) {
    for (const std::string value : {"nan", "-inf", "1e999"}) {
      const CliRun run = grader.run(grade(classFolder(), out(), option + "=" + value));
      EXPECT_EQ(run.exitCode, 3) << option << " " << value;
      EXPECT_THAT(run.err, HasSubstr("'" + value + "' is not a finite number")) << option << " " << value;
    }
  }
  const CliRun check = runGrader("check " + shellQuote((classFolder() / "anna").string()) + " --timeout nan");
  EXPECT_EQ(check.exitCode, 3);
  EXPECT_FALSE(fs::exists(out())) << "nothing is written for a bad command line";
}

}  // namespace
}  // namespace grader::e2e
