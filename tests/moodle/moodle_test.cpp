// The Moodle stage on its own: the strings table, CSV as Moodle writes and reads it, reading a downloaded
// worksheet in each language and filling it byte for byte; and the importer model the end-to-end test
// relies on, held to the rules it models (tests/moodle/importer_model.h names the Moodle functions).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grader/moodle/csv.h"
#include "grader/moodle/moodle_strings.h"
#include "grader/moodle/worksheet.h"
#include "importer_model.h"

namespace grader::moodle {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

const fs::path kWorksheets = fs::path(GRADER_SOURCE_DIR) / "tests" / "moodle" / "worksheets";

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

Worksheet worksheet(const std::string& name) {
  Result<Worksheet> sheet = readWorksheet(name, readBytes(kWorksheets / name));
  EXPECT_TRUE(sheet.ok()) << (sheet.ok() ? "" : formatDiagnostic(sheet.diagnostics().front()));
  return sheet.ok() ? std::move(sheet).value() : Worksheet{};
}

std::string refusal(const std::string& bytes) {
  Result<Worksheet> sheet = readWorksheet("w.csv", bytes);
  return sheet.ok() ? "" : formatDiagnostic(sheet.diagnostics().front());
}

TEST(MoodleStrings, EveryLanguageHasEveryColumnTheImporterMatches) {
  for (const LanguageStrings& s : allLanguages()) {
    for (const std::string_view text : {s.identifier, s.grade, s.lastModifiedGrade, s.maximumGrade,
                                        s.fullName, s.feedbackComments, s.participantPrefix, s.overrideBox})
      EXPECT_FALSE(text.empty()) << languageCode(s.language);
    EXPECT_TRUE(s.decimalSeparator == '.' || s.decimalSeparator == ',');
    EXPECT_EQ(parseLanguage(languageCode(s.language)), s.language);
  }
  EXPECT_EQ(strings(Language::Catalan).lastModifiedGrade, "Darrera modificació (qualificació)");
  EXPECT_EQ(strings(Language::Spanish).grade, "Calificación");
  EXPECT_FALSE(parseLanguage("fr").has_value());
}

TEST(MoodleStrings, ParticipantNumbersAreReadInEveryLanguagesFormAndWrittenWithTheSpace) {
  EXPECT_EQ(participantNumber("Participant 12345"), "12345");
  EXPECT_EQ(participantNumber("Participant12345"), "12345");  // ca pack: no trailing space
  EXPECT_EQ(participantNumber("Participante 12345"), "12345");
  EXPECT_EQ(participantNumber("Participante12345"), "12345");  // es pack
  EXPECT_FALSE(participantNumber("Participant 12a45").has_value());
  EXPECT_FALSE(participantNumber("anna-puig").has_value());
  EXPECT_FALSE(participantNumber("Participant ").has_value());
  EXPECT_EQ(identifierFor(Language::English, "12345"), "Participant 12345");
  EXPECT_EQ(identifierFor(Language::Catalan, "12345"), "Participant 12345");
  EXPECT_EQ(identifierFor(Language::Spanish, "12345"), "Participante 12345");
}

TEST(MoodleCsv, CellsAreQuotedAsPhpsFputcsvQuotesThem) {
  EXPECT_EQ(csvCell("Identifier"), "Identifier");
  EXPECT_EQ(csvCell("Full name"), "\"Full name\"");
  EXPECT_EQ(csvCell("7,25"), "\"7,25\"");
  EXPECT_EQ(csvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvCell("a\tb"), "\"a\tb\"");
  EXPECT_EQ(csvCell(""), "");
  EXPECT_EQ(csvCell("a;b", ';'), "\"a;b\"");
  EXPECT_EQ(spreadsheetSafe("=1+1"), "'=1+1");
  EXPECT_EQ(spreadsheetSafe("@x"), "'@x");
  EXPECT_EQ(spreadsheetSafe("\rx"), "'\rx");
  EXPECT_EQ(spreadsheetSafe("Anna"), "Anna");
}

TEST(MoodleCsv, ParsingKeepsEachCellsBytesAndReadsQuotesAndLineBreaks) {
  const std::string bytes =
      "\xEF\xBB\xBF"
      "a,\"b c\",\"x\"\"y\"\r\n\"multi\nline\",,z\n\nlast";
  const CsvTable t = parseCsv(bytes, ',');
  EXPECT_TRUE(t.byteOrderMark);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[0].cells[1].text, "b c");
  EXPECT_EQ(t.rows[0].cells[2].text, "x\"y");
  EXPECT_EQ(bytes.substr(t.rows[0].cells[2].begin, t.rows[0].cells[2].end - t.rows[0].cells[2].begin),
            "\"x\"\"y\"");
  EXPECT_EQ(t.rows[1].cells[0].text, "multi\nline");
  EXPECT_EQ(t.rows[1].line, 2u);
  EXPECT_EQ(t.rows[1].cells.size(), 3u);
  EXPECT_TRUE(t.rows[2].blank());
  EXPECT_EQ(t.rows[3].line, 5u);
  EXPECT_EQ(t.rows[3].cells[0].text, "last");
}

TEST(MoodleWorksheet, IsReadInEachLanguageWithItsDecimalsAndColumns) {
  const Worksheet en = worksheet("en.csv");
  EXPECT_EQ(en.language, Language::English);
  EXPECT_EQ(en.columns.identifier, 0u);
  EXPECT_EQ(en.columns.grade, 4u);
  EXPECT_EQ(en.columns.maximumGrade, 5u);
  EXPECT_EQ(en.columns.lastModified, 8u);
  EXPECT_EQ(en.columns.feedback, 9u);
  EXPECT_DOUBLE_EQ(en.maximumGrade, 100.0);
  EXPECT_EQ(en.decimals, 2);
  EXPECT_EQ(en.decimalSeparator, '.');
  ASSERT_EQ(en.rows.size(), 5u);
  EXPECT_EQ(en.rows[0].participant, "12345");
  EXPECT_TRUE(en.notes.empty()) << formatDiagnostic(en.notes.front());  // English dates: Moodle reads them

  const Worksheet ca = worksheet("ca.csv");
  EXPECT_EQ(ca.language, Language::Catalan);
  EXPECT_EQ(ca.decimalSeparator, ',');
  EXPECT_EQ(ca.feedbackHeader, "Comentaris de retroacció.");
  EXPECT_EQ(ca.rows[1].identifier, "Participant12346");
  EXPECT_EQ(ca.rows[1].participant, "12346");
  // Bernat already has a grade, dated in Catalan: strtotime() cannot read it, so Moodle skips him.
  ASSERT_EQ(ca.notes.size(), 1u);
  EXPECT_THAT(ca.notes[0].message,
              HasSubstr("1 participant already has a grade in Moodle whose \"Darrera modificació "
                        "(qualificació)\" date (\"divendres, 11 desembre 2026, 10:30\") is not in English"));
  EXPECT_THAT(ca.notes[0].hint, HasSubstr("Permet l'actualització de registres"));

  const Worksheet es = worksheet("es.csv");
  EXPECT_EQ(es.language, Language::Spanish);
  EXPECT_DOUBLE_EQ(es.maximumGrade, 10.0);
  EXPECT_EQ(es.columns.feedback, 9u);
}

TEST(MoodleWorksheet, ASpreadsheetsSemicolonResaveIsReadAndTheUploadSeparatorNamed) {
  std::string bytes = readBytes(kWorksheets / "en.csv");
  std::string semicolons;
  for (const CsvRow& row : parseCsv(bytes, ',').rows) {
    for (std::size_t i = 0; i < row.cells.size(); ++i)
      semicolons += (i ? ";" : "") + csvCell(row.cells[i].text, ';');
    semicolons += "\r\n";
  }
  Result<Worksheet> sheet = readWorksheet("resaved.csv", semicolons);
  ASSERT_TRUE(sheet.ok());
  EXPECT_EQ(sheet->table.delimiter, ';');
  EXPECT_THAT(formatDiagnostic(sheet->notes.front()), HasSubstr("choose \"semicolon\" as the separator"));
}

TEST(MoodleWorksheet, AFileMoodleWouldRefuseIsRefusedWithWhatToDo) {
  EXPECT_THAT(
      refusal("Identifier,Grade,\"Feedback comments\"\n\"Participant 1\",5,\n"),
      HasSubstr("no \"Last modified (grade)\" column (in en), and Moodle refuses a worksheet without it "
                "(\"Moodle could not read the uploaded worksheet."));
  EXPECT_THAT(
      refusal("name,points\nanna,5\n"),
      HasSubstr(
          "no Identifier, Grade and Last modified (grade) columns in English, Catalan or Spanish (it has "
          "\"name\", \"points\")"));
  EXPECT_THAT(
      refusal("Identifier,Grade,Scale,\"Last modified (grade)\"\n\"Participant 1\",Good,\"Good\nBad\",-\n"),
      HasSubstr("graded with a scale"));
  EXPECT_THAT(refusal("Identifier,Grade,\"Last modified (grade)\"\n\"Participant 1\",5,-\n"),
              HasSubstr("no \"Maximum grade\" column"));
  EXPECT_THAT(
      refusal("Identifier,Grade,\"Maximum grade\",\"Last modified (grade)\"\n\"Participant 1\",5,10.00\n"),
      HasSubstr("line 2 has 3 cells and the header 4"));
  EXPECT_THAT(
      refusal("Identifier,Grade,\"Maximum grade\",\"Last modified (grade)\"\n\"Participant 1\",5,ten,-\n"),
      HasSubstr("the maximum grade \"ten\" is not a positive number"));
  EXPECT_THAT(refusal("Identificador,Qualificaci\xF3,x\n"), HasSubstr("not UTF-8"));
  EXPECT_THAT(refusal(""), HasSubstr("it is empty"));
  // Every refusal tells where to get a worksheet Moodle takes.
  EXPECT_THAT(refusal("name,points\n"), HasSubstr("Download grading worksheet"));
}

TEST(MoodleWorksheet, PointsAreScaledToTheMaximumAndRoundedHalfUpToItsDecimals) {
  EXPECT_DOUBLE_EQ(scaleGrade(7.25, 10, 100, 2), 72.5);
  EXPECT_DOUBLE_EQ(scaleGrade(2, 3, 10, 2), 6.67);
  EXPECT_DOUBLE_EQ(scaleGrade(1, 8, 10, 1), 1.3);  // 1.25 rounds up
  EXPECT_DOUBLE_EQ(scaleGrade(7.25, 10, 100, 0), 73);
  EXPECT_DOUBLE_EQ(scaleGrade(10, 10, 7, 2), 7);
  EXPECT_DOUBLE_EQ(scaleGrade(3, 0, 10, 2), 0);
  EXPECT_EQ(formatDecimal(97.5, 2, ','), "97,50");
  EXPECT_EQ(formatDecimal(73, 0, '.'), "73");
}

TEST(MoodleWorksheet, FillingChangesOnlyTheGradeAndFeedbackCellsOfGradedRows) {
  const Worksheet ca = worksheet("ca.csv");
  const FilledWorksheet filled = fillWorksheet(
      ca, {{"12345", "12345", 10.0, 10.0, "10/10: every criterion passed"},
           {"12347", "12347", std::nullopt, 10.0, "Not graded: no vertex shader found in your submission"},
           {"12348", "12348", 9.75, 10.0, "=9.75/10"},
           {"loose", "", 5.0, 10.0, "x"},
           {"12399", "12399", 5.0, 10.0, "x"}});
  EXPECT_EQ(filled.filledRows, 3u);
  EXPECT_EQ(filled.rowsWithoutSubmission, (std::vector<std::string>{"Participant12346", "Participant12349"}));
  EXPECT_EQ(filled.submissionsWithoutRow, (std::vector<std::string>{"loose", "12399"}));
  // The expected file: the original with those cells, and only those, rewritten.
  std::string expected = readBytes(kWorksheets / "ca.csv");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = expected.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    expected.replace(at, from.size(), to);
  };
  replace(
      "Participant12345,\"Anna Puig\",anna.puig@example.edu,\"S'ha tramès per qualificar\",,\"100,00\",Sí,"
      "\"dijous, 10 desembre 2026, 09:14\",-,\n",
      "Participant12345,\"Anna Puig\",anna.puig@example.edu,\"S'ha tramès per "
      "qualificar\",\"100,00\",\"100,00\",Sí,"
      "\"dijous, 10 desembre 2026, 09:14\",-,\"10/10: every criterion passed\"\n");
  replace(
      "Participant12347,\"Carla Roca\",carla.roca@example.edu,\"S'ha tramès per qualificar\",,\"100,00\",Sí,"
      "\"dijous, 10 desembre 2026, 23:40\",-,\n",
      "Participant12347,\"Carla Roca\",carla.roca@example.edu,\"S'ha tramès per qualificar\",,\"100,00\",Sí,"
      "\"dijous, 10 desembre 2026, 23:40\",-,\"Not graded: no vertex shader found in your submission\"\n");
  replace(
      "Participant12348,\"Dani Ruiz\",dani.ruiz@example.edu,\"S'ha tramès per qualificar\",,\"100,00\",Sí,"
      "\"divendres, 11 desembre 2026, 08:05\",-,\n",
      "Participant12348,\"Dani Ruiz\",dani.ruiz@example.edu,\"S'ha tramès per "
      "qualificar\",\"97,50\",\"100,00\",Sí,"
      "\"divendres, 11 desembre 2026, 08:05\",-,'=9.75/10\n");
  EXPECT_EQ(filled.bytes, expected);
  EXPECT_EQ(filled.bytes.substr(0, 3), "\xEF\xBB\xBF");
}

TEST(MoodleWorksheet, TwoSubmissionsOfOneParticipantLeaveTheirRowAlone) {
  const Worksheet en = worksheet("en.csv");
  const FilledWorksheet filled =
      fillWorksheet(en, {{"12345", "12345", 10.0, 10.0, "a"}, {"12345-2", "12345", 0.0, 10.0, "b"}});
  EXPECT_EQ(filled.ambiguousParticipants, std::vector<std::string>{"12345"});
  EXPECT_EQ(filled.filledRows, 0u);
  EXPECT_EQ(filled.bytes, en.bytes);
}

}  // namespace
}  // namespace grader::moodle

namespace grader::moodle_model {
namespace {

using testing::HasSubstr;

Site englishSite() {
  Site site;
  site.participants[12345] = {};
  site.participants[12346] = {3.5, 1796000000 - 3600, "old", false};
  return site;
}

TEST(ImporterModel, RefusesAFileWithoutTheThreeColumnsOrWithRaggedRows) {
  EXPECT_EQ(upload(englishSite(), "Identifier,Grade\n\"Participant 12345\",5\n").reason,
            "invalidgradeimport");
  const Import taken = upload(englishSite(), "Identifier,Grade,\"Last modified (grade)\"\nx,5,now\n");
  EXPECT_FALSE(taken.refused);
  EXPECT_EQ(taken.unmatched, std::vector<std::string>{"x"});  // passed over without a word
  EXPECT_EQ(upload(englishSite(), "Identifier,Grade,\"Last modified (grade)\"\nx,5\n").reason,
            "csvweirdcolumns");
  EXPECT_EQ(upload(englishSite(), "Identifier,Grade,\"Last modified (grade)\"\nx,5,now,extra\n").reason,
            "csvweirdcolumns");
  Site catalan = englishSite();
  catalan.gradeHeader = "Qualificació";
  EXPECT_EQ(upload(catalan, "Identifier,Grade,\"Last modified (grade)\"\n").reason, "invalidgradeimport");
}

TEST(ImporterModel, StripsThePrefixsBytesBeforeLookingTheNumberUp) {
  Site site = englishSite();
  const std::string csv = "Identifier,Grade,\"Last modified (grade)\"\n\"Participant 12345\",5,now\n";
  EXPECT_EQ(upload(site, csv).grades.at(12345), 5.0);
  site.participantPrefix = "Participant";  // a pack without the space: " 12345" still names 12345
  EXPECT_EQ(upload(site, csv).grades.at(12345), 5.0);
  // Without the space, a prefix one byte longer than the site's eats a digit: 2345 is nobody here.
  site.participantPrefix = "Participant ";
  const Import cut = upload(site, "Identifier,Grade,\"Last modified (grade)\"\nParticipant12345,5,now\n");
  EXPECT_TRUE(cut.grades.empty());
  EXPECT_EQ(cut.unmatched, std::vector<std::string>{"Participant12345"});
}

TEST(ImporterModel, SkipsEmptyStaleAndOutOfRangeGradesAsMoodleDoes) {
  Site site = englishSite();
  site.participants[12347] = {};
  const std::string csv =
      "Identifier,Grade,\"Last modified (grade)\",\"Feedback comments\"\n"
      "\"Participant 12345\",,now,why\n"   // empty: no grade, feedback yes
      "\"Participant 12346\",4,,f\n"       // empty date, a record: stale
      "\"Participant 12347\",11,now,g\n";  // above the maximum 10
  const Import plain = upload(site, csv);
  EXPECT_EQ(plain.skipped.at(12345), "empty");
  EXPECT_EQ(plain.feedback.at(12345), "why");
  EXPECT_EQ(plain.skipped.at(12346), "stale");
  EXPECT_FALSE(plain.feedback.count(12346));
  EXPECT_EQ(plain.skipped.at(12347), "above the maximum");
  const Import overridden = upload(site, csv, true);
  EXPECT_EQ(overridden.grades.at(12346), 4.0);
  EXPECT_EQ(overridden.feedback.at(12346), "f");
  // "now" is the upload's moment: never older than Moodle's grade.
  EXPECT_EQ(upload(site, "Identifier,Grade,\"Last modified (grade)\"\n\"Participant 12346\",4,now\n")
                .grades.at(12346),
            4.0);
}

TEST(ImporterModel, ReadsDecimalsWithTheLanguagesSeparatorAndDatesOnlyInEnglish) {
  Site site = englishSite();
  const std::string commas =
      "Identifier,Grade,\"Last modified (grade)\"\n\"Participant 12345\",\"7,5\",now\n";
  EXPECT_EQ(upload(site, commas).grades.at(12345), 7.0);  // English reads "7,5" as 7
  site.decimalSeparator = ',';
  EXPECT_EQ(upload(site, commas).grades.at(12345), 7.5);
  EXPECT_EQ(strtotime("Friday, 11 December 2026, 10:30 AM", 0), strtotime("11 December 2026, 10:30", 0));
  EXPECT_EQ(*strtotime("Friday, 11 December 2026, 10:30 PM", 0) -
                *strtotime("Friday, 11 December 2026, 10:30 AM", 0),
            12 * 3600);
  EXPECT_FALSE(strtotime("divendres, 11 desembre 2026, 10:30", 0).has_value());
  EXPECT_FALSE(strtotime("-", 0).has_value());
  EXPECT_EQ(strtotime("now", 42), 42);
}

TEST(ImporterModel, NeverReadsAFeedbackColumnAtIndexZero) {
  Site site = englishSite();
  const Import r = upload(
      site,
      "\"Feedback comments\",Identifier,Grade,\"Last modified (grade)\"\nf,\"Participant 12345\",5,now\n");
  EXPECT_EQ(r.grades.at(12345), 5.0);
  EXPECT_TRUE(r.feedback.empty());
}

}  // namespace
}  // namespace grader::moodle_model
