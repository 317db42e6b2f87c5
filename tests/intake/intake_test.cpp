#include "grader/intake/intake.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <map>
#include <sstream>

#include "grader/core/file_name.h"
#include "tests/intake/archive_builder.h"
#include "tests/unprivileged.h"

namespace grader::intake {
namespace {

namespace fs = std::filesystem;
using fixtures::ArchiveFormat;
using fixtures::listTree;
using fixtures::readFile;
using fixtures::TempFolder;
using fixtures::writeArchive;
using fixtures::writeFile;
using testing::ElementsAre;
using testing::HasSubstr;
using testing::IsEmpty;
using testing::Not;

constexpr const char* kShader = "#version 330 core\nvoid main() {}\n";

std::string text(const Diagnostics& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

std::vector<std::string> ids(const ClassIntake& intake) {
  std::vector<std::string> out;
  for (const Submission& s : intake.submissions) out.push_back(s.id);
  return out;
}

const Submission& byId(const ClassIntake& intake, const std::string& id) {
  const auto found = std::find_if(intake.submissions.begin(), intake.submissions.end(),
                                  [&](const Submission& s) { return s.id == id; });
  if (found == intake.submissions.end()) throw std::runtime_error("no submission " + id);
  return *found;
}

/// Every test works in a fresh temporary folder holding input/ (what the instructor downloaded) and
/// work/ (intake's); `outsideWork()` lists everything else in it, to show intake wrote nothing there.
class IntakeTest : public testing::Test {
 protected:
  IntakeTest() : temp_("intake") {}
  const fs::path& root() const { return temp_.path(); }
  fs::path input() const { return root() / "input"; }
  fs::path work() const { return root() / "work"; }
  std::vector<std::string> outsideWork() const {
    std::vector<std::string> paths = listTree(root());
    std::erase_if(paths, [](const std::string& p) { return p == "work" || p.starts_with("work/"); });
    return paths;
  }
  ClassIntake takeInOk(const fs::path& what, const IntakeLimits& limits = {}) {
    const std::vector<std::string> before = outsideWork();
    Result<ClassIntake> intake = takeIn(what, work(), limits);
    EXPECT_EQ(outsideWork(), before) << "intake wrote outside its work folder";
    if (!intake) {
      ADD_FAILURE() << text(intake.diagnostics());
      return {};
    }
    return std::move(intake).value();
  }

 private:
  TempFolder temp_;
};

// --- Layouts --------------------------------------------------------------------------------------------

TEST_F(IntakeTest, AFolderOfFoldersTakesEachFolderAsItIs) {
  writeFile(input() / "anna/Lab 3/shaders/basicLlumShader.vert", kShader);
  writeFile(input() / "bernat/shaders/basicLlumShader.vert", kShader);
  writeFile(input() / "readme.txt", "grading notes");
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("anna", "bernat"));
  const Submission& anna = byId(intake, "anna");
  EXPECT_EQ(anna.folder, input() / "anna");
  EXPECT_EQ(anna.name, "anna");
  EXPECT_EQ(anna.identifier, "anna");
  EXPECT_FALSE(anna.refusal);
  EXPECT_THAT(text(intake.notes), HasSubstr("skipped the loose file 'readme.txt'"));
  EXPECT_THAT(listTree(work()), IsEmpty()) << "folders without archives are not copied";
}

TEST_F(IntakeTest, AFolderOfArchivesUnpacksEachIntoTheWorkFolder) {
  fs::create_directories(input());
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip,
               {fixtures::file("Lab3/shaders/basicLlumShader.vert", kShader)});
  writeArchive(input() / "bernat.tar.gz", ArchiveFormat::TarGz, {fixtures::file("shaders/a.vert", kShader)});
  writeArchive(input() / "carla.tgz", ArchiveFormat::TarGz, {fixtures::file("x.vert", kShader)});
  writeArchive(input() / "dani.tar", ArchiveFormat::Tar, {fixtures::file("y.vert", kShader)});
  writeFile(input() / "enric/z.vert", kShader);
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("anna", "bernat", "carla", "dani", "enric"));
  const Submission& anna = byId(intake, "anna");
  EXPECT_EQ(anna.folder, work() / "anna");
  EXPECT_EQ(readFile(anna.folder / "Lab3/shaders/basicLlumShader.vert"), kShader);
  EXPECT_THAT(text(anna.notes), HasSubstr("unpacked anna.zip (1 file)"));
  EXPECT_TRUE(fs::exists(byId(intake, "bernat").folder / "shaders/a.vert"));
  EXPECT_TRUE(fs::exists(byId(intake, "carla").folder / "x.vert"));
  EXPECT_TRUE(fs::exists(byId(intake, "dani").folder / "y.vert"));
  EXPECT_EQ(byId(intake, "enric").folder, input() / "enric");
}

TEST_F(IntakeTest, AMoodleClassZipGivesParticipantNumbersAndNames) {
  fs::create_directories(input());
  const fs::path lab3 = root() / "lab3.zip";
  writeArchive(lab3, ArchiveFormat::Zip,
               {fixtures::file("lab3/shaders/basicLlumShader.vert", kShader),
                fixtures::file("lab3/MyGLWidget.cpp", "")});
  const fs::path classZip = input() / "IDI-Lab3-123.zip";
  writeArchive(
      classZip, ArchiveFormat::Zip,
      {fixtures::file("Núria Vidal Roca_12345_assignsubmission_file_/Lab 3/shaders/basicLlumShader.vert",
                      kShader),
       fixtures::file("Anna Puig i Font_23456_assignsubmission_file_/lab3.zip", readFile(lab3)),
       fixtures::file("Anna Puig i Font_23456_assignsubmission_onlinetext_/onlinetext.html", "<p>done</p>"),
       fixtures::file("Pere Soler_34567_assignsubmission_onlinetext_/onlinetext.html", "<p>no files</p>")});
  fs::remove(lab3);
  const ClassIntake intake = takeInOk(classZip);
  EXPECT_THAT(ids(intake), ElementsAre("12345", "23456", "34567"));

  const Submission& nuria = byId(intake, "12345");
  EXPECT_EQ(nuria.name, "Núria Vidal Roca");
  EXPECT_EQ(nuria.identifier, "Participant 12345");
  EXPECT_EQ(nuria.folder, work() / "12345");
  EXPECT_EQ(readFile(nuria.folder / "Lab 3/shaders/basicLlumShader.vert"), kShader);

  const Submission& anna = byId(intake, "23456");
  EXPECT_EQ(anna.name, "Anna Puig i Font");
  EXPECT_TRUE(fs::exists(anna.folder / "lab3/lab3/shaders/basicLlumShader.vert"));
  EXPECT_FALSE(fs::exists(anna.folder / "lab3.zip")) << "the unpacked archive replaces the upload";
  EXPECT_FALSE(fs::exists(anna.folder / "onlinetext.html"));
  EXPECT_THAT(
      text(anna.notes),
      HasSubstr("ignored Anna Puig i Font_23456_assignsubmission_onlinetext_: the online text, since the "
                "student also handed in files"));
  EXPECT_THAT(text(anna.notes), HasSubstr("unpacked lab3.zip (2 files) into lab3/"));

  const Submission& pere = byId(intake, "34567");
  EXPECT_EQ(readFile(pere.folder / "onlinetext.html"), "<p>no files</p>")
      << "only an online text: that is it";
  EXPECT_THAT(text(intake.notes), HasSubstr("unpacked IDI-Lab3-123.zip: 3 submissions"));
}

TEST_F(IntakeTest, AClassArchiveInASingleFolderIsUnwrapped) {
  fs::create_directories(input());
  const fs::path classTar = input() / "class.tar.gz";
  writeArchive(classTar, ArchiveFormat::TarGz,
               {fixtures::folder("IDI Lab3/"),
                fixtures::file("IDI Lab3/Anna Puig_23456_assignsubmission_file_/shaders/x.vert", kShader),
                fixtures::file("IDI Lab3/Jordi Mas_45678_assignsubmission_file_/x.vert", kShader),
                fixtures::file("__MACOSX/IDI Lab3/._x.vert", "")});
  const ClassIntake intake = takeInOk(classTar);
  EXPECT_THAT(ids(intake), ElementsAre("23456", "45678"));
  EXPECT_TRUE(fs::exists(byId(intake, "23456").folder / "shaders/x.vert"));
}

TEST_F(IntakeTest, AClassArchiveOfStudentArchivesAndFoldersUnpacksEach) {
  fs::create_directories(input());
  const fs::path anna = root() / "anna.zip";
  writeArchive(anna, ArchiveFormat::Zip, {fixtures::file("Lab3/shaders/x.vert", kShader)});
  const fs::path bernat = root() / "bernat.tar.gz";
  writeArchive(bernat, ArchiveFormat::TarGz, {fixtures::file("shaders/y.vert", kShader)});
  const fs::path classZip = input() / "class.zip";
  writeArchive(classZip, ArchiveFormat::Zip,
               {fixtures::file("anna.zip", readFile(anna)), fixtures::file("bernat.tar.gz", readFile(bernat)),
                fixtures::file("carla/z.vert", kShader), fixtures::file("index.html", "")});
  fs::remove(anna);
  fs::remove(bernat);
  const ClassIntake intake = takeInOk(classZip);
  EXPECT_THAT(ids(intake), ElementsAre("anna", "bernat", "carla"));
  EXPECT_THAT(listTree(work() / "anna"), ElementsAre("Lab3", "Lab3/shaders", "Lab3/shaders/x.vert"));
  EXPECT_THAT(listTree(work() / "bernat"), ElementsAre("shaders", "shaders/y.vert"));
  EXPECT_EQ(readFile(byId(intake, "carla").folder / "z.vert"), kShader);
  EXPECT_THAT(text(intake.notes), HasSubstr("skipped the loose file 'index.html'"));
}

TEST_F(IntakeTest, MoodleFlatFilesGoToTheirStudent) {
  fs::create_directories(input());
  const fs::path lab3 = root() / "lab3.zip";
  writeArchive(lab3, ArchiveFormat::Zip, {fixtures::file("shaders/basicLlumShader.vert", kShader)});
  const fs::path classZip = input() / "class.zip";
  writeArchive(classZip, ArchiveFormat::Zip,
               {fixtures::file("Anna Puig_23456_assignsubmission_file_lab3.zip", readFile(lab3)),
                fixtures::file("Anna Puig_23456_assignsubmission_file_notes.txt", "notes")});
  fs::remove(lab3);
  const ClassIntake intake = takeInOk(classZip);
  ASSERT_THAT(ids(intake), ElementsAre("23456"));
  const Submission& anna = intake.submissions[0];
  EXPECT_EQ(anna.name, "Anna Puig");
  EXPECT_TRUE(fs::exists(anna.folder / "lab3/shaders/basicLlumShader.vert"));
  EXPECT_EQ(readFile(anna.folder / "notes.txt"), "notes");
}

TEST_F(IntakeTest, AStudentsUploadedZipIsUnpackedIntoACopyAndTheDownloadIsLeftAlone) {
  const fs::path student = input() / "Anna Puig_23456_assignsubmission_file_";
  writeFile(student / "README.txt", "read me");
  writeArchive(student / "lab3.zip", ArchiveFormat::Zip,
               {fixtures::file("Lab 3/lab3 final/shaders/basicLlumShader.vert", kShader),
                fixtures::file("Lab 3/lab3 final/build/moc_MyGLWidget.o", fixtures::randomBytes(1000))});
  const std::vector<std::string> downloaded = listTree(input());
  const ClassIntake intake = takeInOk(input());
  ASSERT_THAT(ids(intake), ElementsAre("23456"));
  const Submission& anna = intake.submissions[0];
  EXPECT_EQ(anna.folder, work() / "23456");
  EXPECT_EQ(anna.identifier, "Participant 23456");
  EXPECT_EQ(readFile(anna.folder / "README.txt"), "read me");
  EXPECT_EQ(readFile(anna.folder / "lab3/Lab 3/lab3 final/shaders/basicLlumShader.vert"), kShader);
  EXPECT_FALSE(fs::exists(anna.folder / "lab3.zip"));
  EXPECT_EQ(listTree(input()), downloaded) << "the download is never modified";
}

TEST_F(IntakeTest, ArchivesInsideAnUploadedArchiveStayPacked) {
  const fs::path inner = root() / "inner.zip";
  writeArchive(inner, ArchiveFormat::Zip, {fixtures::file("deep.vert", kShader)});
  writeFile(input() / "anna/placeholder.txt", "");
  writeArchive(input() / "anna/lab3.zip", ArchiveFormat::Zip,
               {fixtures::file("shaders/x.vert", kShader), fixtures::file("old/inner.zip", readFile(inner))});
  fs::remove(inner);
  const ClassIntake intake = takeInOk(input());
  const Submission& anna = byId(intake, "anna");
  EXPECT_TRUE(fs::is_regular_file(anna.folder / "lab3/old/inner.zip"));
  EXPECT_FALSE(fs::exists(anna.folder / "lab3/old/inner"));
}

TEST_F(IntakeTest, AStudentsArchiveHoldingAnArchiveUnpacksBoth) {
  const fs::path lab3 = root() / "lab3.zip";
  writeArchive(lab3, ArchiveFormat::Zip, {fixtures::file("shaders/x.vert", kShader)});
  fs::create_directories(input());
  writeArchive(input() / "anna.tar.gz", ArchiveFormat::TarGz, {fixtures::file("lab3.zip", readFile(lab3))});
  fs::remove(lab3);
  const ClassIntake intake = takeInOk(input());
  EXPECT_TRUE(fs::exists(byId(intake, "anna").folder / "lab3/shaders/x.vert"));
  EXPECT_FALSE(fs::exists(byId(intake, "anna").folder / "lab3.zip"));
}

TEST_F(IntakeTest, DuplicateIdsGetSuffixesAndANote) {
  writeFile(input() / "anna/x.vert", kShader);
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip, {fixtures::file("x.vert", kShader)});
  writeArchive(input() / "anna.tar.gz", ArchiveFormat::TarGz, {fixtures::file("x.vert", kShader)});
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("anna", "anna-2", "anna-3"));
  EXPECT_EQ(byId(intake, "anna").folder, input() / "anna");
  const Submission& second = byId(intake, "anna-2");
  EXPECT_EQ(second.name, "anna-2");
  EXPECT_EQ(second.identifier, "anna-2");
  EXPECT_THAT(text(second.notes),
              HasSubstr("'anna.tar.gz' has the same id 'anna' as 'anna': its id is 'anna-2'"));
  EXPECT_TRUE(fs::exists(byId(intake, "anna-3").folder / "x.vert"));
}

TEST_F(IntakeTest, AnArchiveOfOneProjectIsOneSubmission) {
  fs::create_directories(input());
  writeArchive(input() / "lab3.zip", ArchiveFormat::Zip,
               {fixtures::file("Lab3/MyGLWidget.cpp", "// loads shaders/basicLlumShader.vert"),
                fixtures::file("Lab3/shaders/basicLlumShader.vert", kShader)});
  const ClassIntake intake = takeInOk(input() / "lab3.zip");
  ASSERT_THAT(ids(intake), ElementsAre("lab3"));
  EXPECT_TRUE(fs::exists(intake.submissions[0].folder / "Lab3/shaders/basicLlumShader.vert"));
}

// --- Refusals and security ------------------------------------------------------------------------------

TEST_F(IntakeTest, EntriesWithAbsolutePathsOrDotDotAreRefusedAndNotWritten) {
  fs::create_directories(input());
  const std::string escapee = (root() / "escaped.vert").string();  // absolute, inside the watched folder
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip,
               {fixtures::file("../evil.vert", "evil"), fixtures::file("shaders/../../../evil.vert", "evil"),
                fixtures::file("/etc/evil", "evil"), fixtures::file(escapee, "evil"),
                fixtures::file("shaders/basicLlumShader.vert", kShader)});
  const ClassIntake intake = takeInOk(input());
  const Submission& anna = byId(intake, "anna");
  EXPECT_FALSE(anna.refusal);
  EXPECT_THAT(text(anna.notes),
              HasSubstr("warning: refused the entry '../evil.vert' in anna.zip: its path climbs"));
  EXPECT_THAT(text(anna.notes), HasSubstr("refused the entry 'shaders/../../../evil.vert' in anna.zip"));
  EXPECT_THAT(text(anna.notes),
              HasSubstr("warning: refused the entry '/etc/evil' in anna.zip: its path is absolute"));
  EXPECT_THAT(text(anna.notes), HasSubstr("refused the entry '" + escapee + "' in anna.zip"));
  EXPECT_FALSE(fs::exists("/etc/evil"));
  EXPECT_THAT(listTree(work()), ElementsAre("anna", "anna/shaders", "anna/shaders/basicLlumShader.vert"));
}

TEST_F(IntakeTest, LinksAreNeverCreated) {
  fs::create_directories(input());
  writeArchive(
      input() / "anna.tar.gz", ArchiveFormat::TarGz,
      {fixtures::file("shaders/basicLlumShader.vert", kShader),
       fixtures::symlink("shaders/passwd.vert", "/etc/passwd"), fixtures::symlink("shaders/up", "../../x"),
       fixtures::symlink("shaders/alias.vert", "basicLlumShader.vert"),
       fixtures::hardlink("copy.vert", "shaders/basicLlumShader.vert"),
       fixtures::hardlink("stolen", "/etc/shadow")});
  writeArchive(input() / "bernat.zip", ArchiveFormat::Zip,
               {fixtures::file("x.vert", kShader), fixtures::symlink("y.vert", "/etc/passwd")});
  const ClassIntake intake = takeInOk(input());
  const std::string anna = text(byId(intake, "anna").notes);
  EXPECT_THAT(anna, HasSubstr("warning: refused the symbolic link 'shaders/passwd.vert' -> '/etc/passwd' in "
                              "anna.tar.gz: it points outside the submission"));
  EXPECT_THAT(anna, HasSubstr("warning: refused the symbolic link 'shaders/up' -> '../../x' in anna.tar.gz"));
  EXPECT_THAT(anna,
              HasSubstr("note: skipped the symbolic link 'shaders/alias.vert' -> 'basicLlumShader.vert' in "
                        "anna.tar.gz (links are not unpacked; it points inside the submission)"));
  EXPECT_THAT(anna, HasSubstr("note: skipped the hard link 'copy.vert' -> 'shaders/basicLlumShader.vert'"));
  EXPECT_THAT(anna, HasSubstr("warning: refused the hard link 'stolen' -> '/etc/shadow'"));
  EXPECT_THAT(text(byId(intake, "bernat").notes),
              HasSubstr("refused the symbolic link 'y.vert' -> '/etc/passwd' in bernat.zip"));
  for (const std::string& path : listTree(work())) {
    EXPECT_FALSE(fs::is_symlink(work() / path)) << path;
    EXPECT_THAT(path, Not(HasSubstr("passwd")));
    EXPECT_THAT(path, Not(HasSubstr("stolen")));
  }
}

TEST_F(IntakeTest, DeviceFilesAndFifosAreSkipped) {
  fs::create_directories(input());
  writeArchive(input() / "anna.tar", ArchiveFormat::Tar,
               {fixtures::file("x.vert", kShader), fixtures::fifo("pipe"), fixtures::charDevice("dev/null")});
  const ClassIntake intake = takeInOk(input());
  const std::string notes = text(byId(intake, "anna").notes);
  EXPECT_THAT(notes, HasSubstr("warning: refused the FIFO 'pipe' in anna.tar"));
  EXPECT_THAT(notes, HasSubstr("warning: refused the device file 'dev/null' in anna.tar"));
  EXPECT_THAT(listTree(work()), ElementsAre("anna", "anna/x.vert"));
}

TEST_F(IntakeTest, AZipBombStopsAtTheLimitAndLeavesNothing) {
  fs::create_directories(input());
  writeArchive(input() / "bomb.zip", ArchiveFormat::Zip,
               {fixtures::file("x.vert", kShader), fixtures::zeroFile("zeros.bin", 100ull << 20)});
  writeArchive(input() / "bomb2.tar.gz", ArchiveFormat::TarGz,
               {fixtures::zeroFile("zeros.bin", 100ull << 20)});
  writeFile(input() / "fine/x.vert", kShader);
  const ClassIntake intake = takeInOk(input(), {.maxSubmissionBytes = 1 << 20});
  for (const char* id : {"bomb", "bomb2"}) {
    const Submission& bomb = byId(intake, id);
    ASSERT_TRUE(bomb.refusal) << id;
    EXPECT_THAT(*bomb.refusal,
                HasSubstr(" is larger than the 1 MiB limit per submission (stopped at 'zeros.bin')"));
    EXPECT_TRUE(bomb.folder.empty());
    EXPECT_FALSE(fs::exists(work() / id)) << "the partial unpack is removed";
  }
  EXPECT_THAT(*byId(intake, "bomb").refusal, HasSubstr("bomb.zip is larger"));
  EXPECT_FALSE(byId(intake, "fine").refusal);
}

TEST_F(IntakeTest, TheLimitCountsEverythingWhileUnpacking) {
  std::vector<fixtures::TestEntry> entries;
  for (int i = 0; i < 30; ++i)
    entries.push_back(fixtures::zeroFile("build/part" + std::to_string(i) + ".o", 64 << 10));
  fs::create_directories(input());
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip, entries);
  const ClassIntake intake = takeInOk(input(), {.maxSubmissionBytes = 1 << 20});
  const Submission& anna = byId(intake, "anna");
  ASSERT_TRUE(anna.refusal);
  EXPECT_THAT(*anna.refusal, HasSubstr("anna.zip is larger than the 1 MiB limit per submission (stopped at "
                                       "'build/part16.o'); hand it in again without build folders"));
  EXPECT_FALSE(fs::exists(work() / "anna"));
}

TEST_F(IntakeTest, TooManyEntriesAreRefused) {
  std::vector<fixtures::TestEntry> entries;
  for (int i = 0; i < 50; ++i) entries.push_back(fixtures::file("f" + std::to_string(i), ""));
  fs::create_directories(input());
  writeArchive(input() / "anna.tar.gz", ArchiveFormat::TarGz, entries);
  writeFile(input() / "bernat/a", "");
  writeFile(input() / "bernat/b", "");
  writeFile(input() / "bernat/c", "");
  const ClassIntake intake = takeInOk(input(), {.maxEntries = 2});
  ASSERT_TRUE(byId(intake, "anna").refusal);
  EXPECT_THAT(*byId(intake, "anna").refusal,
              HasSubstr("anna.tar.gz holds more than the 2 files allowed per submission"));
  ASSERT_TRUE(byId(intake, "bernat").refusal);
  EXPECT_THAT(*byId(intake, "bernat").refusal,
              HasSubstr("the folder bernat holds more than the 2 files allowed"));
}

TEST_F(IntakeTest, AFolderOverTheLimitIsRefused) {
  writeFile(input() / "anna/build/lab3", fixtures::randomBytes(2 << 20));
  const ClassIntake intake = takeInOk(input(), {.maxSubmissionBytes = 1 << 20});
  ASSERT_TRUE(byId(intake, "anna").refusal);
  EXPECT_THAT(
      *byId(intake, "anna").refusal,
      HasSubstr("the folder anna is larger than the 1 MiB limit per submission (stopped at 'build/lab3')"));
}

TEST_F(IntakeTest, ATruncatedArchiveIsRefusedNamingIt) {
  fs::create_directories(input());
  for (const auto& [name, format] :
       {std::pair{"anna.zip", ArchiveFormat::Zip}, {"bernat.tar.gz", ArchiveFormat::TarGz}}) {
    const fs::path archive = input() / name;
    writeArchive(archive, format,
                 {fixtures::file("shaders/x.vert", kShader),
                  fixtures::file("big.bin", fixtures::randomBytes(200000))});
    fs::resize_file(archive, fs::file_size(archive) / 2);
  }
  const ClassIntake intake = takeInOk(input());
  for (const char* id : {"anna", "bernat"}) {
    const Submission& s = byId(intake, id);
    ASSERT_TRUE(s.refusal) << id;
    EXPECT_THAT(*s.refusal, HasSubstr(" is damaged or is not an archive the grader can read ("));
    EXPECT_TRUE(s.folder.empty());
    EXPECT_FALSE(fs::exists(work() / id));
  }
  EXPECT_THAT(*byId(intake, "anna").refusal, HasSubstr("anna.zip is damaged"));
  EXPECT_THAT(*byId(intake, "bernat").refusal, HasSubstr("bernat.tar.gz is damaged"));
}

TEST_F(IntakeTest, RandomBytesNamedZipAreRefused) {
  writeFile(input() / "anna.zip", fixtures::randomBytes(4096, 7));
  writeFile(input() / "bernat/lab3.zip", fixtures::randomBytes(4096, 8));
  const ClassIntake intake = takeInOk(input());
  ASSERT_TRUE(byId(intake, "anna").refusal);
  EXPECT_THAT(*byId(intake, "anna").refusal,
              HasSubstr("anna.zip is damaged or is not an archive the grader can read"));
  ASSERT_TRUE(byId(intake, "bernat").refusal);
  EXPECT_THAT(*byId(intake, "bernat").refusal, HasSubstr("lab3.zip is damaged"));
  EXPECT_FALSE(fs::exists(work() / "bernat"));
}

TEST_F(IntakeTest, SymbolicLinksInTheInputAreNotFollowed) {
  writeFile(root() / "secret/answers.vert", "secret");
  writeFile(input() / "anna/x.vert", kShader);
  writeFile(input() / "carla/x.vert", kShader);
  writeArchive(input() / "carla/lab3.zip", ArchiveFormat::Zip, {fixtures::file("y.vert", kShader)});
  fs::create_symlink(root() / "secret/answers.vert", input() / "anna/answers.vert");
  fs::create_symlink(root() / "secret/answers.vert", input() / "carla/answers.vert");
  fs::create_directory_symlink(root() / "secret", input() / "bernat");
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("anna", "carla"));
  EXPECT_THAT(text(intake.notes), HasSubstr("warning: skipped the symbolic link 'bernat' -> '" +
                                            (root() / "secret").string() + "': it points outside"));
  EXPECT_THAT(
      text(byId(intake, "anna").notes),
      HasSubstr("warning: ignored the symbolic link 'answers.vert' -> '" +
                (root() / "secret/answers.vert").string() + "' in anna: it points outside the submission"));
  EXPECT_FALSE(fs::exists(byId(intake, "carla").folder / "answers.vert")) << "the copy leaves links out";
  EXPECT_TRUE(fs::exists(byId(intake, "carla").folder / "x.vert"));
}

TEST_F(IntakeTest, AHostileClassArchiveWritesNothingOutsideTheWorkFolder) {
  fs::create_directories(input());
  const fs::path classZip = input() / "class.zip";
  writeArchive(
      classZip, ArchiveFormat::Zip,
      {fixtures::file("Anna Puig_23456_assignsubmission_file_/x.vert", kShader),
       fixtures::file("Anna Puig_23456_assignsubmission_file_/../../escaped.vert", "evil"),
       fixtures::file("../escaped.vert", "evil"), fixtures::file((root() / "escaped.vert").string(), "evil"),
       fixtures::symlink("Anna Puig_23456_assignsubmission_file_/other",
                         "../Jordi Mas_45678_assignsubmission_file_"),
       fixtures::file("Jordi Mas_45678_assignsubmission_file_/x.vert", kShader)});
  const ClassIntake intake = takeInOk(classZip);
  EXPECT_THAT(ids(intake), ElementsAre("23456", "45678"));
  EXPECT_THAT(text(intake.notes), HasSubstr("refused the entry '../escaped.vert' in class.zip"));
  EXPECT_THAT(text(intake.notes),
              HasSubstr("refused the entry '" + (root() / "escaped.vert").string() + "'"));
  const std::string anna = text(byId(intake, "23456").notes);
  EXPECT_THAT(anna,
              HasSubstr("refused the entry 'Anna Puig_23456_assignsubmission_file_/../../escaped.vert'"));
  EXPECT_THAT(anna, HasSubstr("refused the symbolic link 'Anna Puig_23456_assignsubmission_file_/other'"));
  EXPECT_THAT(listTree(work()), ElementsAre("23456", "23456/x.vert", "45678", "45678/x.vert"));
}

TEST_F(IntakeTest, AZipBombInAClassArchiveRefusesOnlyThatStudent) {
  fs::create_directories(input());
  const fs::path classZip = input() / "class.zip";
  writeArchive(classZip, ArchiveFormat::Zip,
               {fixtures::zeroFile("Anna Puig_23456_assignsubmission_file_/zeros.bin", 100ull << 20),
                fixtures::file("Jordi Mas_45678_assignsubmission_file_/x.vert", kShader)});
  const ClassIntake intake = takeInOk(classZip, {.maxSubmissionBytes = 1 << 20});
  const Submission& anna = byId(intake, "23456");
  ASSERT_TRUE(anna.refusal);
  EXPECT_THAT(*anna.refusal,
              HasSubstr("Anna Puig_23456_assignsubmission_file_ (in class.zip) is larger than the "
                        "1 MiB limit per submission"));
  EXPECT_FALSE(fs::exists(work() / "23456"));
  EXPECT_FALSE(byId(intake, "45678").refusal);
}

TEST_F(IntakeTest, ADamagedClassArchiveKeepsTheStudentsBeforeTheDamage) {
  fs::create_directories(input());
  const fs::path classTar = input() / "class.tar.gz";
  writeArchive(
      classTar, ArchiveFormat::TarGz,
      {fixtures::file("Anna Puig_23456_assignsubmission_file_/x.vert", kShader),
       fixtures::file("Jordi Mas_45678_assignsubmission_file_/big.bin", fixtures::randomBytes(400000))});
  fs::resize_file(classTar, fs::file_size(classTar) * 3 / 4);
  const ClassIntake intake = takeInOk(classTar);
  EXPECT_THAT(ids(intake), ElementsAre("23456", "45678"));
  EXPECT_FALSE(byId(intake, "23456").refusal);
  EXPECT_FALSE(byId(intake, "23456").problem);
  // The download is damaged, not Jordi's work: not refused, not graded on a part of it, taken in again later.
  const Submission& jordi = byId(intake, "45678");
  EXPECT_FALSE(jordi.refusal);
  ASSERT_TRUE(jordi.problem);
  EXPECT_EQ(jordi.problem->origin, FaultOrigin::Instructor);
  EXPECT_THAT(jordi.problem->forInstructor,
              HasSubstr("class.tar.gz is damaged (" ));
  EXPECT_THAT(jordi.problem->forInstructor,
              HasSubstr(") inside Jordi Mas_45678_assignsubmission_file_: download the submissions again"));
  EXPECT_THAT(jordi.problem->forStudent, HasSubstr("this is not a problem of your work"));
  EXPECT_TRUE(jordi.folder.empty());
  EXPECT_THAT(text(intake.notes), HasSubstr("warning: class.tar.gz is damaged"));
}

// --- Failures -------------------------------------------------------------------------------------------

TEST_F(IntakeTest, AMissingInputFails) {
  Result<ClassIntake> intake = takeIn(input(), work(), {});
  ASSERT_FALSE(intake);
  EXPECT_EQ(intake.diagnostics()[0].message, "no such file or folder: " + input().string());
}

TEST_F(IntakeTest, AnInputWithoutSubmissionsFails) {
  writeFile(input() / "readme.txt", "");
  Result<ClassIntake> intake = takeIn(input(), work(), {});
  ASSERT_FALSE(intake);
  EXPECT_THAT(intake.diagnostics()[0].message, HasSubstr("no submissions in " + input().string()));
  EXPECT_THAT(text(intake.diagnostics()), HasSubstr("skipped the loose file 'readme.txt'"));
}

TEST_F(IntakeTest, AClassArchiveThatIsNotAnArchiveFails) {
  writeFile(input() / "class.zip", fixtures::randomBytes(1000, 3));
  Result<ClassIntake> intake = takeIn(input() / "class.zip", work(), {});
  ASSERT_FALSE(intake);
  EXPECT_THAT(intake.diagnostics()[0].message, HasSubstr("cannot read " + (input() / "class.zip").string() +
                                                         ": it is damaged or is not an archive ("));
}

TEST_F(IntakeTest, AnInputInsideTheWorkFolderFails) {
  writeFile(work() / "class/anna/x.vert", kShader);
  Result<ClassIntake> intake = takeIn(work() / "class", work(), {});
  ASSERT_FALSE(intake);
  EXPECT_EQ(intake.diagnostics()[0].message, "the input " + (work() / "class").string() +
                                                 " is inside the work folder " + work().string() +
                                                 ": intake replaces what it finds there");
  ASSERT_FALSE(takeIn(work(), work(), {}));
}

TEST_F(IntakeTest, AWorkFolderInsideTheInputIsLeftOut) {
  writeFile(input() / "anna/x.vert", kShader);
  writeArchive(input() / "bernat.zip", ArchiveFormat::Zip, {fixtures::file("x.vert", kShader)});
  Result<ClassIntake> intake = takeIn(input(), input() / "out/intake", {});
  ASSERT_TRUE(intake);
  EXPECT_THAT(ids(*intake), ElementsAre("anna", "bernat"));
  EXPECT_EQ(intake->submissions[1].folder, input() / "out/intake/bernat");
  EXPECT_THAT(text(intake->notes), HasSubstr("skipped 'out': it holds the work folder"));
  Result<ClassIntake> again = takeIn(input(), input() / "out/intake", {});
  ASSERT_TRUE(again);
  EXPECT_THAT(ids(*again), ElementsAre("anna", "bernat"))
      << "a second run does not take in the first's output";
}

// --- Not the student's doing ---------------------------------------------------------------------------

/// takeIn run as a user the permissions apply to (tests/unprivileged.h); each submission as a line
/// "id<TAB>refused|problem|ok<TAB>the problem's origin and forInstructor, or the refusal".
std::map<std::string, std::string> takeInUnprivileged(const fs::path& input, const fs::path& work,
                                                      const fs::path& report) {
  const int code = testing_support::runUnprivileged([&] {
    Result<ClassIntake> intake = takeIn(input, work, {});
    std::ofstream out(report);
    if (!intake) {
      out << "failed\t" << text(intake.diagnostics());
      return 1;
    }
    for (const Submission& s : intake->submissions) {
      out << s.id << "\t"
          << (s.problem ? std::string("problem\t") + faultOriginName(s.problem->origin) + ": " +
                              s.problem->forInstructor + " | " + s.problem->forStudent
              : s.refusal ? "refused\t" + *s.refusal
                          : "ok\t" + s.folder.string())
          << "\n";
    }
    return 0;
  });
  EXPECT_EQ(code, 0) << readFile(report);
  std::map<std::string, std::string> lines;
  std::istringstream in(readFile(report));
  for (std::string line; std::getline(in, line);) {
    const std::size_t tab = line.find('\t');
    lines[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return lines;
}

TEST_F(IntakeTest, UnreadablePartsOfTheInputAreTheInstructorsProblemNeverSkipped) {
  writeFile(input() / "anna/Lab/shaders/x.vert", kShader);
  writeFile(input() / "anna/old/stale.vert", "stale");
  writeFile(input() / "bernat/shaders/x.vert", kShader);
  writeArchive(input() / "bernat/lab3.zip", ArchiveFormat::Zip, {fixtures::file("notes.txt", "notes")});
  writeFile(input() / "carla/x.vert", kShader);
  writeArchive(input() / "dani.zip", ArchiveFormat::Zip, {fixtures::file("x.vert", kShader)});
  writeFile(input() / "Eva Puig_777_assignsubmission_file_x.vert", kShader);
  writeFile(input() / "ferran/x.vert", kShader);
  fs::create_directories(work());
  testing_support::handOver(root());
  const std::vector<fs::path> revoked = {input() / "anna/Lab/shaders", input() / "bernat/shaders", input() / "carla",
                                         input() / "dani.zip", input() / "Eva Puig_777_assignsubmission_file_x.vert"};
  for (const fs::path& path : revoked) fs::permissions(path, fs::perms::none);
  const std::map<std::string, std::string> taken = takeInUnprivileged(input(), work(), root() / "report.txt");
  for (const fs::path& path : revoked) fs::permissions(path, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);

  EXPECT_THAT(taken.at("ferran"), HasSubstr("ok\t"));
  for (const auto& [id, path] : std::vector<std::pair<std::string, fs::path>>{
           {"anna", input() / "anna/Lab/shaders"}, {"bernat", input() / "bernat/shaders"}, {"carla", input() / "carla"},
           {"dani", input() / "dani.zip"}, {"777", input() / "Eva Puig_777_assignsubmission_file_x.vert"}}) {
    EXPECT_THAT(taken.at(id), HasSubstr("problem\tinstructor: cannot read " + path.string() + " (Permission denied)"))
        << id;
    EXPECT_THAT(taken.at(id), HasSubstr("then run again with --resume")) << id;
    EXPECT_THAT(taken.at(id), HasSubstr("| the grader could not read your submission: this is a problem of the "
                                        "grading machine, not of your work"))
        << id;
  }
}

TEST_F(IntakeTest, AnIncidentalArchiveThatCannotBeUnpackedIsAWarningNotARefusal) {
  writeFile(input() / "anna/shaders/x.vert", kShader);
  writeFile(input() / "anna/empty.zip", "");
  writeFile(input() / "anna/notes.zip", "these are my notes, not a zip");
  const fs::path old = input() / "anna/old.tar.gz";
  writeArchive(old, ArchiveFormat::TarGz, {fixtures::file("big.bin", fixtures::randomBytes(200000))});
  fs::resize_file(old, fs::file_size(old) / 2);
  writeFile(input() / "Pau Soler_555_assignsubmission_file_shader.vert", kShader);
  writeFile(input() / "Pau Soler_555_assignsubmission_file_old.zip", fixtures::randomBytes(3000, 4));
  const ClassIntake intake = takeInOk(input());
  const Submission& anna = byId(intake, "anna");
  EXPECT_FALSE(anna.refusal);
  EXPECT_FALSE(anna.problem);
  EXPECT_EQ(readFile(anna.folder / "shaders/x.vert"), kShader);
  for (const char* name : {"empty.zip", "notes.zip", "old.tar.gz"})
    EXPECT_THAT(text(anna.notes), HasSubstr("warning: could not unpack " + std::string(name) + " (")) << name;
  EXPECT_THAT(text(anna.notes), HasSubstr("it is left out; if it holds your work, pack it again"));
  EXPECT_FALSE(fs::exists(anna.folder / "old")) << "nothing half-unpacked is left to grade";
  const Submission& pau = byId(intake, "555");
  EXPECT_FALSE(pau.refusal);
  EXPECT_EQ(readFile(pau.folder / "shader.vert"), kShader);
}

TEST_F(IntakeTest, AnEncryptedEntryIsSkippedNotTheWholeSubmission) {
  fs::create_directories(input());
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip,
               {fixtures::file("shaders/x.vert", kShader), fixtures::encryptedFile("notes.txt", "private")});
  const ClassIntake intake = takeInOk(input());
  const Submission& anna = byId(intake, "anna");
  ASSERT_FALSE(anna.refusal) << *anna.refusal;
  EXPECT_EQ(readFile(anna.folder / "shaders/x.vert"), kShader);
  EXPECT_FALSE(fs::exists(anna.folder / "notes.txt"));
  EXPECT_THAT(text(anna.notes),
              HasSubstr("skipped the encrypted entry 'notes.txt' in anna.zip: it cannot be read without its password"));
}

TEST_F(IntakeTest, OneParticipantNumberUnderTwoNamesIsTwoStudentsEachOnTheirOwnFiles) {
  writeFile(input() / "Anna Puig_123_assignsubmission_file_/anna.vert", "anna's");
  writeFile(input() / "Bernat Soler_123_assignsubmission_file_/bernat.vert", "bernat's");
  writeFile(input() / "Carla Mas_124_assignsubmission_file_/carla.vert", "carla's");
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("123", "123-2", "124"));
  const Submission& anna = byId(intake, "123");
  const Submission& bernat = byId(intake, "123-2");
  EXPECT_EQ(anna.name, "Anna Puig");
  EXPECT_EQ(bernat.name, "Bernat Soler");
  EXPECT_EQ(readFile(anna.folder / "anna.vert"), "anna's");
  EXPECT_FALSE(fs::exists(anna.folder / "bernat.vert"));
  EXPECT_EQ(readFile(bernat.folder / "bernat.vert"), "bernat's");
  for (const Submission* s : {&anna, &bernat}) {
    ASSERT_TRUE(s->identityConflict);
    EXPECT_THAT(*s->identityConflict,
                HasSubstr("participant number 123 is on 2 students of the download ('Anna Puig' and 'Bernat Soler')"));
  }
  EXPECT_FALSE(byId(intake, "124").identityConflict);
  const std::string notes = text(intake.notes);
  EXPECT_EQ(notes.find("participant number 123"), notes.rfind("participant number 123")) << "told once:\n" << notes;
}

TEST_F(IntakeTest, AnEarlierRunsOutputFolderIsNotAStudent) {
  writeFile(input() / "anna/x.vert", kShader);
  writeFile(input() / "grader-results/run-manifest.json", "{}");
  writeFile(input() / "grader-results/students/anna/report.txt", "10/10");
  const ClassIntake intake = takeInOk(input());
  EXPECT_THAT(ids(intake), ElementsAre("anna"));
  EXPECT_THAT(text(intake.notes), HasSubstr("skipped 'grader-results': it holds run-manifest.json, so it is the "
                                            "output folder of an earlier grader run"));
}

TEST_F(IntakeTest, NamesAreMadeValidUtf8Once) {
  writeFile(input() / "Jos\xe9 Puig_12345_assignsubmission_file_/x.vert", kShader);
  writeFile(input() / "caf\xe9/x.vert", kShader);
  const ClassIntake intake = takeInOk(input());
  EXPECT_EQ(byId(intake, "12345").name, "Jos\xEF\xBF\xBD Puig");
  EXPECT_EQ(readFile(byId(intake, "caf\xEF\xBF\xBD").folder / "x.vert"), kShader);
}

TEST_F(IntakeTest, FileNamesThatAreNotUtf8AreGivenValidOnesInACopy) {
  // A zip made by an old Windows tool names "Iluminació" in code page 437 (0xA2), without the UTF-8 flag; a
  // folder copied from a Latin-1 system names "Il·luminació" in Latin-1. The worker gets paths as JSON, where such
  // bytes do not survive: intake's copy gives every name valid UTF-8.
  fs::create_directories(input());
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip, {fixtures::file("IluminaciX/shaders/x.vert", kShader)});
  std::string zip = readFile(input() / "anna.zip");
  for (std::size_t at = zip.find("IluminaciX"); at != std::string::npos; at = zip.find("IluminaciX", at))
    zip.replace(at, 10, "Iluminaci\xa2");
  writeFile(input() / "anna.zip", zip);
  writeFile(input() / "bernat" / "Il\xb7luminaci\xf3" / "shaders" / "x.vert", kShader);
  writeFile(input() / "Carla Mas_5_assignsubmission_file_" / "caf\xe9.zip", "");  // an archive to leave out
  writeFile(input() / "Carla Mas_5_assignsubmission_file_" / "x.vert", kShader);
  fs::create_directories(input() / "Dani Roca_6_assignsubmission_file_");
  writeArchive(input() / "Dani Roca_6_assignsubmission_file_" / "lab \xe9t\xe9.zip", ArchiveFormat::Zip,
               {fixtures::file("shaders/x.vert", kShader)});
  const ClassIntake intake = takeInOk(input());
  for (const Submission& s : intake.submissions) {
    EXPECT_FALSE(s.refusal) << s.id;
    EXPECT_FALSE(s.problem) << s.id;
    for (const std::string& path : listTree(s.folder)) EXPECT_TRUE(isValidUtf8(path)) << s.id << ": " << path;
  }
  EXPECT_EQ(readFile(byId(intake, "anna").folder / "Iluminaci\xEF\xBF\xBD/shaders/x.vert"), kShader);
  EXPECT_TRUE(byId(intake, "bernat").copied);
  EXPECT_EQ(readFile(byId(intake, "bernat").folder / "Il\xEF\xBF\xBDluminaci\xEF\xBF\xBD/shaders/x.vert"), kShader);
  EXPECT_EQ(readFile(byId(intake, "6").folder / "lab \xEF\xBF\xBDt\xEF\xBF\xBD/shaders/x.vert"), kShader);
}

TEST_F(IntakeTest, TheClassLimitStopsTakingInWithoutRefusingAnyone) {
  fs::create_directories(input());
  for (const char* name : {"anna.zip", "bernat.zip"})
    writeArchive(input() / name, ArchiveFormat::Zip,
                 {fixtures::file("x.vert", kShader), fixtures::file("data.bin", fixtures::randomBytes(700 << 10))});
  const ClassIntake intake = takeInOk(input(), {.maxClassBytes = 1 << 20});
  EXPECT_FALSE(byId(intake, "anna").problem);
  const Submission& bernat = byId(intake, "bernat");
  EXPECT_FALSE(bernat.refusal);
  ASSERT_TRUE(bernat.problem);
  EXPECT_EQ(bernat.problem->origin, FaultOrigin::Instructor);
  EXPECT_THAT(bernat.problem->forInstructor,
              HasSubstr("the class's unpacked files reached the class limit of 1 MiB (--max-class-mib)"));
  EXPECT_THAT(bernat.problem->forInstructor, HasSubstr("raise --max-class-mib or grade the class in shards"));
  EXPECT_FALSE(fs::exists(work() / "bernat"));
  EXPECT_LE(intake.workBytes, 1u << 20);
}

TEST_F(IntakeTest, AWorkFolderThatCannotBeWrittenIsTheMachinesProblemNotARefusal) {
  fs::create_directories(input());
  writeArchive(input() / "anna.zip", ArchiveFormat::Zip,
               {fixtures::file("x.vert", kShader), fixtures::file("data.bin", fixtures::randomBytes(2 << 20))});
  // A child whose files may not grow past 1 MiB: writes fail as on a full disk (EFBIG here).
  const fs::path report = root() / "report.txt";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit size{1 << 20, 1 << 20};
    ::setrlimit(RLIMIT_FSIZE, &size);
    Result<ClassIntake> intake = takeIn(input(), work(), {});
    std::ofstream out(report);
    if (!intake || intake->submissions.size() != 1) ::_exit(2);
    const Submission& anna = intake->submissions.front();
    out << (anna.refusal ? "refused: " + *anna.refusal : "") << "\n"
        << (anna.problem ? std::string(faultOriginName(anna.problem->origin)) + ": " + anna.problem->forInstructor +
                               " | " + anna.problem->forStudent
                         : "no problem");
    out.close();
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const std::string told = readFile(report);
  EXPECT_THAT(told, testing::StartsWith("\nmachine: cannot write "));
  EXPECT_THAT(told, HasSubstr("(File too large): free some disk space (or give another --out), then run again"));
  EXPECT_THAT(told, HasSubstr("| the grader could not unpack your submission (its disk was full): this is not a "
                              "problem of your work"));
  EXPECT_FALSE(fs::exists(work() / "anna"));
}

TEST_F(IntakeTest, TheWorkFolderIsEmptiedFirst) {
  writeFile(work() / "left-the-class/x.vert", kShader);
  writeFile(input() / "anna/x.vert", kShader);
  (void)takeInOk(input());
  EXPECT_FALSE(fs::exists(work() / "left-the-class"));
}

TEST_F(IntakeTest, OnlyTheWantedStudentsAreTakenIn) {
  fs::create_directories(input());
  for (const char* name : {"anna.zip", "bernat.zip"})
    writeArchive(input() / name, ArchiveFormat::Zip, {fixtures::file("x.vert", kShader)});
  Result<ClassIntake> intake = takeIn(input(), work(), {}, [](const std::string& id) { return id == "anna"; });
  ASSERT_TRUE(intake.ok());
  EXPECT_THAT(ids(*intake), ElementsAre("anna"));
  EXPECT_FALSE(fs::exists(work() / "bernat"));
}

TEST_F(IntakeTest, AnOverLongNameGetsABoundedFolderAndANote) {
  const std::string longName(200, 'n');
  writeFile(input() / longName / "x.vert", kShader);
  writeArchive(input() / longName / "lab3.zip", ArchiveFormat::Zip, {fixtures::file("y.vert", kShader)});
  const ClassIntake intake = takeInOk(input());
  const Submission& student = byId(intake, longName);
  EXPECT_EQ(student.folder, work() / safeFileName(longName));
  EXPECT_LE(student.folder.filename().string().size(), kMaxFileNameBytes);
  EXPECT_TRUE(fs::exists(student.folder / "lab3/y.vert"));
  EXPECT_THAT(text(intake.notes), HasSubstr("is not a safe folder name (too long"));
}

// --- Hashing what intake made ---------------------------------------------------------------------------

TEST_F(IntakeTest, AFolderAndTheSameFilesUnpackedHashTheSame) {
  writeFile(input() / "anna/shaders/x.vert", kShader);
  writeArchive(input() / "bernat.zip", ArchiveFormat::Zip, {fixtures::file("shaders/x.vert", kShader)});
  const ClassIntake intake = takeInOk(input());
  EXPECT_EQ(hashSubmissionFolder(byId(intake, "anna").folder),
            hashSubmissionFolder(byId(intake, "bernat").folder));
}

}  // namespace
}  // namespace grader::intake
