// A real `grader grade` of a class downloaded from Moodle, its gradebook.csv uploaded to the model of
// Moodle's importer (importer_model.h) in English, Catalan and Spanish, without a worksheet and filling the
// worksheet Moodle gives (tests/moodle/worksheets/). What each upload would do to each participant is what
// the instructor gets: every graded student's grade lands, an ungraded one's grade stays empty with the
// reason as feedback, and a worksheet's other bytes stay as Moodle wrote them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "grader/moodle/csv.h"
#include "importer_model.h"
#include "tests/e2e/cli_runner.h"
#include "tests/intake/archive_builder.h"

namespace grader::moodle_model {
namespace {

namespace fs = std::filesystem;
using e2e::CliRun;
using e2e::runGrader;
using e2e::shellQuote;
using intake::fixtures::readFile;
using testing::HasSubstr;

const fs::path kSource = GRADER_SOURCE_DIR;
const fs::path kWorksheets = kSource / "tests" / "moodle" / "worksheets";

/// Moodle's participant numbers of the class, and what the default rubric gives each (out of 10).
constexpr long kAnna = 12345, kBernat = 12346, kCarla = 12347, kDani = 12348, kEva = 12349;

/// The site's strings in a language: what get_string() returns with that pack (grader/moodle/
/// moodle_strings.cpp cites the files; here they are written out again, so that a wrong table fails).
Site site(const std::string& language, double maximum) {
  Site s;
  if (language == "ca") {
    s.identifierHeader = "Identificador";
    s.gradeHeader = "Qualificació";
    s.lastModifiedHeader = "Darrera modificació (qualificació)";
    s.feedbackHeader = "Comentaris de retroacció.";
    s.participantPrefix = "Participant";
    s.decimalSeparator = ',';
  } else if (language == "es") {
    s.identifierHeader = "Identificador";
    s.gradeHeader = "Calificación";
    s.lastModifiedHeader = "Última modificación (calificación)";
    s.feedbackHeader = "Comentarios de retroalimentación";
    s.participantPrefix = "Participante";
    s.decimalSeparator = ',';
  }
  s.maximumGrade = maximum;
  for (const long p : {kAnna, kBernat, kCarla, kDani, kEva}) s.participants[p] = {};
  // Bernat was graded by hand before the grader ran: a grade record, modified on Friday 11 December 2026,
  // 10:30 (the worksheets' date for him).
  s.participants[kBernat] = {maximum * 0.35, *strtotime("Friday, 11 December 2026, 10:30 AM", 0), "", false};
  return s;
}

class MoodleImport : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root = new intake::fixtures::TempFolder("moodle-import");
    const fs::path samples = kSource / "submissions-sample";
    const fs::path in = classFolder();
    fs::create_directories(in);
    // As Moodle's "Download all submissions" names the folders; one folder not from Moodle.
    fs::copy(samples / "alba-phong-skeleton", in / "Anna Puig_12345_assignsubmission_file_",
             fs::copy_options::recursive);
    fs::copy(samples / "gina-l-not-normalised", in / "Bernat Vidal_12346_assignsubmission_file_",
             fs::copy_options::recursive);
    fs::create_directories(in / "Carla Roca_12347_assignsubmission_file_");  // no shader: not graded
    std::ofstream(in / "Carla Roca_12347_assignsubmission_file_" / "notes.txt") << "I could not finish\n";
    fs::copy(samples / "fault-no-shininess-zero-check", in / "Dani Ruiz_12348_assignsubmission_file_",
             fs::copy_options::recursive);
    fs::copy(samples / "alba-phong-skeleton", in / "eloi-by-email", fs::copy_options::recursive);
    first = new CliRun(grade(""));
  }
  static void TearDownTestSuite() {
    delete first;
    delete root;
  }
  static fs::path classFolder() { return root->path() / "class"; }
  static fs::path out() { return root->path() / "out"; }
  /// `grader grade` of the class into out(); after the first run every student comes from the journal.
  static CliRun grade(const std::string& more) {
    return runGrader("grade " + shellQuote(classFolder().string()) + " -q --resume --no-html --out " +
                     shellQuote(out().string()) + " " + more);
  }
  static std::string gradebook() { return readFile(out() / "gradebook.csv"); }

  static intake::fixtures::TempFolder* root;
  static CliRun* first;
};
intake::fixtures::TempFolder* MoodleImport::root = nullptr;
CliRun* MoodleImport::first = nullptr;

/// What every upload of the class must do when the grades fit the assignment's maximum.
void expectTheClassLands(const Import& import, double scale, const fs::path& machineFolder) {
  ASSERT_FALSE(import.refused) << import.reason;
  EXPECT_DOUBLE_EQ(import.grades.at(kAnna), 10.0 * scale);
  EXPECT_DOUBLE_EQ(import.grades.at(kDani), 9.75 * scale);
  // Carla has no shader: an empty grade, which Moodle skips, and the reason as her feedback.
  EXPECT_FALSE(import.grades.count(kCarla));
  EXPECT_EQ(import.skipped.at(kCarla), "empty");
  EXPECT_THAT(import.feedback.at(kCarla), HasSubstr("Not graded: no vertex shader found in your submission"));
  EXPECT_THAT(import.feedback.at(kAnna), HasSubstr("10/10: every criterion passed"));
  // No student-facing text names the grading machine's folders.
  for (const auto& [who, text] : import.feedback) {
    EXPECT_EQ(text.find(machineFolder.string()), std::string::npos) << text;
    EXPECT_EQ(text.find("intake"), std::string::npos) << text;
  }
}

TEST_F(MoodleImport, WithoutAWorksheetTheGradebookLandsInEachLanguagesMoodle) {
  ASSERT_EQ(first->exitCode, 2) << first->err;  // Carla could not be graded
  for (const std::string language : {"en", "ca", "es"}) {
    SCOPED_TRACE(language);
    const CliRun run = grade("--gradebook-lang " + language);
    ASSERT_EQ(run.exitCode, 2) << run.err;
    const std::string csv = gradebook();
    Site moodle = site(language, 10.0);
    const Import import = upload(moodle, csv);
    expectTheClassLands(import, 1.0, root->path());
    // "Last modified (grade)" is "now": Bernat's hand grade is not newer than the upload, so the grader's
    // 4 replaces it without the override box.
    EXPECT_DOUBLE_EQ(import.grades.at(kBernat), 4.0);
    // A folder not from Moodle matches nobody: Moodle would drop it silently, the grader says so.
    EXPECT_EQ(import.unmatched, std::vector<std::string>{"eloi-by-email"});
    EXPECT_THAT(run.out, HasSubstr("warning: 1 student without a Moodle participant number (eloi-by-email)"));
    EXPECT_THAT(run.out, HasSubstr("gradebook.csv: for Moodle in " + language));
    // Uploaded in another language's Moodle, the headers do not match and the whole file is refused.
    Site other = site(language == "en" ? "ca" : "en", 10.0);
    EXPECT_EQ(upload(other, csv).reason, "invalidgradeimport");
    // An assignment out of 5: Moodle skips the grades above 5 rather than scaling them.
    Site outOfFive = site(language, 5.0);
    EXPECT_EQ(upload(outOfFive, csv).skipped.at(kAnna), "above the maximum");
  }
  // Whichever prefix the Catalan site's pack has, "Participant 12345" names participant 12345.
  Site withSpace = site("ca", 10.0);
  withSpace.participantPrefix = "Participant ";
  ASSERT_EQ(grade("--gradebook-lang ca").exitCode, 2);
  expectTheClassLands(upload(withSpace, gradebook()), 1.0, root->path());
}

TEST_F(MoodleImport, UngradedAsZeroGivesTheUngradedAZeroThatLands) {
  const CliRun run = grade("--gradebook-lang ca --ungraded-as-zero");
  ASSERT_EQ(run.exitCode, 2) << run.err;
  const Import import = upload(site("ca", 10.0), gradebook());
  EXPECT_DOUBLE_EQ(import.grades.at(kCarla), 0.0);
  EXPECT_THAT(import.feedback.at(kCarla), HasSubstr("Not graded: no vertex shader found"));
}

/// `filled` is `original` with only the Grade and Feedback comments cells of `rows` (0-based data rows)
/// changed: every other byte is the same.
void expectOnlyGradeAndFeedbackChanged(const std::string& original, const std::string& filled,
                                       std::size_t gradeColumn, std::size_t feedbackColumn,
                                       const std::vector<std::size_t>& rows) {
  const moodle::CsvTable before = moodle::parseCsv(original, ',');
  const moodle::CsvTable after = moodle::parseCsv(filled, ',');
  ASSERT_EQ(before.rows.size(), after.rows.size());
  std::string rebuilt = original;
  // Put the filled file's grade and feedback cells into the original, from the end so offsets hold.
  for (std::size_t r = before.rows.size(); r-- > 1;) {
    const bool changed = std::find(rows.begin(), rows.end(), r - 1) != rows.end();
    for (const std::size_t column : {feedbackColumn, gradeColumn}) {
      const moodle::CsvCell& from = after.rows[r].cells[column];
      const moodle::CsvCell& to = before.rows[r].cells[column];
      const std::string cell = filled.substr(from.begin, from.end - from.begin);
      if (!changed) {
        EXPECT_EQ(cell, original.substr(to.begin, to.end - to.begin)) << "row " << r;
      }
      rebuilt.replace(to.begin, to.end - to.begin, cell);
    }
  }
  EXPECT_EQ(rebuilt, filled);
}

TEST_F(MoodleImport, TheCatalanWorksheetIsFilledScaledAndLandsWithTheOverrideBoxForGradedOnes) {
  const fs::path worksheet = kWorksheets / "ca.csv";
  const CliRun run = grade("--moodle-worksheet " + shellQuote(worksheet.string()));
  ASSERT_EQ(run.exitCode, 2) << run.err;
  const std::string original = readFile(worksheet);
  const std::string filled = gradebook();
  expectOnlyGradeAndFeedbackChanged(original, filled, 4, 9, {0, 1, 2, 3});
  EXPECT_THAT(filled,
              HasSubstr("Participant12348,\"Dani Ruiz\",dani.ruiz@example.edu,\"S'ha tramès per qualificar\","
                        "\"97,50\",\"100,00\""));
  EXPECT_THAT(run.out, HasSubstr("gradebook.csv: " + worksheet.string() +
                                 " filled (headers in ca): 4 rows graded, "
                                 "points scaled from 10 to the worksheet's Maximum grade 100"));
  EXPECT_THAT(run.out, HasSubstr("1 worksheet row without a submission, left as it was: Participant12349"));
  EXPECT_THAT(
      run.out,
      HasSubstr("warning: 1 submission without a row in the worksheet, not in the gradebook: eloi-by-email"));
  // Bernat's Moodle grade is dated in Catalan, which strtotime() cannot read: Moodle would skip him, and
  // the grader says so with the box to tick.
  EXPECT_THAT(run.out, HasSubstr("is not in English"));
  EXPECT_THAT(run.out,
              HasSubstr("tick \"Permet l'actualització de registres que s'hagin modificat més recentment"));
  const nlohmann::json manifest =
      nlohmann::json::parse(readFile(out() / "run-manifest.json")).at("gradebook");
  EXPECT_EQ(manifest.at("rowsWithoutSubmission"), nlohmann::json::array({"Participant12349"}));
  EXPECT_EQ(manifest.at("submissionsWithoutRow"), nlohmann::json::array({"eloi-by-email"}));

  const Site moodle = site("ca", 100.0);
  const Import plain = upload(moodle, filled);
  expectTheClassLands(plain, 10.0, root->path());
  EXPECT_EQ(plain.skipped.at(kBernat), "stale");
  const Import overridden = upload(moodle, filled, true);
  expectTheClassLands(overridden, 10.0, root->path());
  EXPECT_DOUBLE_EQ(overridden.grades.at(kBernat), 40.0);
  EXPECT_EQ(overridden.skipped.at(kEva), "empty");  // her row was left alone
}

TEST_F(MoodleImport, TheEnglishWorksheetKeepsMoodlesProtectionOfGradesChangedSinceTheDownload) {
  const fs::path worksheet = kWorksheets / "en.csv";
  const CliRun run = grade("--moodle-worksheet " + shellQuote(worksheet.string()));
  ASSERT_EQ(run.exitCode, 2) << run.err;
  const std::string filled = gradebook();
  expectOnlyGradeAndFeedbackChanged(readFile(worksheet), filled, 4, 9, {0, 1, 2, 3});
  EXPECT_THAT(run.out, testing::Not(HasSubstr("is not in English")));
  Site moodle = site("en", 100.0);
  const Import import = upload(moodle, filled);
  expectTheClassLands(import, 10.0, root->path());
  EXPECT_DOUBLE_EQ(import.grades.at(kBernat), 40.0);  // the worksheet's date is Moodle's: not stale
  // A teacher changed Bernat's grade in Moodle after downloading: Moodle keeps theirs, as it should.
  moodle.participants[kBernat].gradeModified = *moodle.participants[kBernat].gradeModified + 3600;
  EXPECT_EQ(upload(moodle, filled).skipped.at(kBernat), "stale");
}

TEST_F(MoodleImport, TheSpanishWorksheetOutOfTenTakesTheRubricsPointsAsTheyAre) {
  const fs::path worksheet = kWorksheets / "es.csv";
  const CliRun run = grade("--moodle-worksheet " + shellQuote(worksheet.string()));
  ASSERT_EQ(run.exitCode, 2) << run.err;
  const std::string filled = gradebook();
  expectOnlyGradeAndFeedbackChanged(readFile(worksheet), filled, 4, 9, {0, 1, 2, 3});
  EXPECT_THAT(filled, HasSubstr("\"9,75\",\"10,00\""));
  const Import import = upload(site("es", 10.0), filled, true);
  expectTheClassLands(import, 1.0, root->path());
  EXPECT_DOUBLE_EQ(import.grades.at(kBernat), 4.0);
}

TEST_F(MoodleImport, ShardsFillingTheWorksheetMergeIntoTheWholeClasssWorksheet) {
  const fs::path worksheet = kWorksheets / "ca.csv";
  ASSERT_EQ(grade("--moodle-worksheet " + shellQuote(worksheet.string())).exitCode, 2);
  const std::string whole = gradebook();
  std::string shards;
  for (const char* shard : {"1/2", "2/2"}) {
    const fs::path folder = root->path() / ("shard-" + std::string(1, shard[0]));
    runGrader("grade " + shellQuote(classFolder().string()) + " -q --no-html --shard " + shard + " --out " +
              shellQuote(folder.string()) + " --moodle-worksheet " + shellQuote(worksheet.string()));
    shards += " " + shellQuote(folder.string());
  }
  const CliRun merged = runGrader("merge --out " + shellQuote((root->path() / "merged").string()) + shards);
  ASSERT_EQ(merged.exitCode, 0) << merged.err;
  EXPECT_EQ(readFile(root->path() / "merged" / "gradebook.csv"), whole);
  // A shard graded without the worksheet does not merge with one graded with it.
  const fs::path plain = root->path() / "shard-plain";
  runGrader("grade " + shellQuote(classFolder().string()) + " -q --no-html --shard 2/2 --out " + shellQuote(plain.string()));
  const CliRun mixed = runGrader("merge --out " + shellQuote((root->path() / "mixed").string()) + " " +
                                 shellQuote((root->path() / "shard-1").string()) + " " + shellQuote(plain.string()));
  EXPECT_EQ(mixed.exitCode, 3);
  EXPECT_THAT(mixed.err, HasSubstr("gradebook was made with other options than the first shard's"));
}

TEST_F(MoodleImport, AWorksheetTheGraderCannotRecogniseIsAUsageErrorBeforeAnyGrading) {
  const fs::path bad = root->path() / "grades.csv";
  std::ofstream(bad) << "name,points\nanna,5\n";
  const CliRun run = grade("--moodle-worksheet " + shellQuote(bad.string()));
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_THAT(run.err,
              HasSubstr(bad.string() + ": error: " + bad.string() +
                        ": not a grading worksheet Moodle would take: its first row has no Identifier, Grade "
                        "and Last modified (grade) columns in English, Catalan or Spanish"));
  EXPECT_THAT(run.err, HasSubstr("Download grading worksheet"));
}

}  // namespace
}  // namespace grader::moodle_model
