// The journal as a killed batch leaves it: whole lines are kept, a torn last line is cut off.

#include "grader/batch/journal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <optional>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace grader::batch {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

report::StudentRecord record(const std::string& id, const std::string& key) {
  report::StudentRecord r;
  r.student = {id, "Name " + id, "Participant " + id};
  r.key = key;
  r.verdict = "passed";
  r.graded = true;
  r.points = 10;
  r.maxPoints = 10;
  r.resultJson = "{\"verdict\":\"passed\"}";
  return r;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class JournalTest : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("journal-test-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    Result<OutputFolder> opened = OutputFolder::open(dir);
    ASSERT_TRUE(opened.ok());
    out.emplace(std::move(opened).value());
  }
  void TearDown() override {
    out.reset();
    fs::remove_all(dir);
  }
  Result<Journal> open(bool resume) { return Journal::open(*out, "journal.jsonl", resume); }
  fs::path dir;
  std::optional<OutputFolder> out;
  fs::path path() const { return dir / "journal.jsonl"; }
};

TEST_F(JournalTest, ResumingKeepsWhatWasAppended) {
  {
    Result<Journal> journal = open(false);
    ASSERT_TRUE(journal.ok());
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
    ASSERT_TRUE(journal->append(record("b", "k2")).ok());
  }
  Result<Journal> resumed = open(true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 2u);
  ASSERT_TRUE(resumed->find("a", "k1").has_value());
  EXPECT_EQ(resumed->find("a", "k1")->student.name, "Name a");
  // A changed submission (another key) is not taken from the journal.
  EXPECT_FALSE(resumed->find("a", "other").has_value());
  EXPECT_TRUE(resumed->notes().empty());
}

TEST_F(JournalTest, ATornLastLineIsCutOffAndGradedAgain) {
  {
    Result<Journal> journal = open(false);
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
  }
  const std::string whole = readAll(path());
  std::ofstream(path(), std::ios::app) << report::encodeRecord(record("b", "k2")).substr(0, 40);  // killed mid-write
  Result<Journal> resumed = open(true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 1u);
  EXPECT_FALSE(resumed->find("b", "k2").has_value());
  ASSERT_EQ(resumed->notes().size(), 1u);
  EXPECT_THAT(resumed->notes().front().message, HasSubstr("last line was cut off"));
  EXPECT_EQ(readAll(path()), whole);  // the torn bytes are gone before anything is appended
  ASSERT_TRUE(resumed->append(record("b", "k2")).ok());
  Result<Journal> again = open(true);
  EXPECT_EQ(again->size(), 2u);
  EXPECT_TRUE(again->notes().empty());
}

TEST_F(JournalTest, AnUnreadableLineIsSkippedWithItsLineNumber) {
  std::ofstream(path()) << report::encodeRecord(record("a", "k1")) << "\n{\"garbage\": 1}\n";
  Result<Journal> resumed = open(true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 1u);
  ASSERT_EQ(resumed->notes().size(), 1u);
  EXPECT_EQ(resumed->notes().front().where.line, 2);
  EXPECT_THAT(resumed->notes().front().message, HasSubstr("graded again"));
}

TEST_F(JournalTest, AFreshRunStartsAnEmptyJournal) {
  {
    Result<Journal> journal = open(false);
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
  }
  Result<Journal> fresh = open(false);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(fresh->size(), 0u);
  EXPECT_EQ(readAll(path()), "");
}

TEST_F(JournalTest, AnUnwritableJournalSaysWhere) {
  fs::create_directories(path());  // a folder where the journal goes
  Result<Journal> journal = open(false);
  ASSERT_FALSE(journal.ok());
  EXPECT_THAT(journal.diagnostics().front().message, HasSubstr("cannot write " + path().string()));
}

TEST_F(JournalTest, AJournalThatIsALinkIsRefusedAndWhatItPointsToIsLeftAlone) {
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_symlink(victim, path());
  for (const bool resume : {false, true}) {
    Result<Journal> journal = open(resume);
    ASSERT_FALSE(journal.ok());
    EXPECT_THAT(journal.diagnostics().front().message, HasSubstr(path().string() + " is a symbolic link"));
  }
  EXPECT_EQ(readAll(victim), "precious\n");
}

TEST_F(JournalTest, ARecordNotGradedForAReasonOutsideTheStudentsWorkIsGradedAgain) {
  {
    Result<Journal> journal = open(false);
    report::StudentRecord failed = record("a", "k1");
    failed.verdict = "internal-error";
    failed.graded = false;
    failed.points.reset();
    ASSERT_TRUE(journal->append(failed).ok());
    report::StudentRecord timedOut = record("b", "k2");
    timedOut.verdict = "timed-out";
    timedOut.graded = false;
    ASSERT_TRUE(journal->append(timedOut).ok());
  }
  Result<Journal> resumed = open(true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_FALSE(resumed->find("a", "k1").has_value()) << "the machine's or the grader's failure is retried";
  ASSERT_TRUE(resumed->find("b", "k2").has_value()) << "a timed-out shader used its own processor time: kept";
  EXPECT_TRUE(recordIsTheStudents(record("x", "k")));
}

TEST_F(JournalTest, AppendGivesTheRecordAsAResumedRunReadsIt) {
  Result<Journal> journal = open(false);
  report::StudentRecord raw = record("a", "k1");
  raw.student.name = "Jos\xe9";  // Latin-1, not UTF-8
  Result<report::StudentRecord> held = journal->append(raw);
  ASSERT_TRUE(held.ok());
  EXPECT_EQ(held->student.name, "Jos\xEF\xBF\xBD");
  EXPECT_EQ(held->resultJson, "") << "kept in the journal only";
  Result<Journal> resumed = open(true);
  const std::optional<report::StudentRecord> found = resumed->find("a", "k1");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->student.name, held->student.name);
  EXPECT_EQ(found->resultJson, "");
  EXPECT_EQ(*resumed->resultJson("a"), "{\"verdict\":\"passed\"}");
}

TEST_F(JournalTest, EachStudentsResultIsReadBackFromTheirLastLine) {
  report::StudentRecord first = record("a", "k1");
  first.resultJson = "{\"attempt\":1}";
  report::StudentRecord second = record("a", "k2");
  second.resultJson = "{\"attempt\":2}";
  report::StudentRecord other = record("b", "k1");
  other.resultJson = "{\"student\":\"b\"}";
  {
    Result<Journal> journal = open(false);
    ASSERT_TRUE(journal->append(first).ok());
    ASSERT_TRUE(journal->append(other).ok());
    ASSERT_TRUE(journal->append(second).ok());
    EXPECT_EQ(*journal->resultJson("a"), "{\"attempt\":2}");
    EXPECT_EQ(*journal->resultJson("b"), "{\"student\":\"b\"}");
  }
  // Read back by a resumed run over lines longer than its read block (64 KiB), and after appending more.
  report::StudentRecord big = record("c", "k1");
  big.resultJson = "{\"text\":\"" + std::string(200000, 'y') + "\"}";
  {
    Result<Journal> resumed = open(true);
    ASSERT_TRUE(resumed.ok());
    EXPECT_EQ(*resumed->resultJson("a"), "{\"attempt\":2}");
    EXPECT_FALSE(resumed->find("a", "k1").has_value()) << "the last line wins";
    EXPECT_TRUE(resumed->find("a", "k2").has_value());
    ASSERT_TRUE(resumed->append(big).ok());
    EXPECT_EQ(*resumed->resultJson("c"), big.resultJson);
  }
  Result<Journal> again = open(true);
  ASSERT_TRUE(again.ok());
  EXPECT_TRUE(again->notes().empty());
  EXPECT_EQ(again->size(), 3u);
  EXPECT_EQ(*again->resultJson("c"), big.resultJson);
  EXPECT_EQ(*again->resultJson("b"), "{\"student\":\"b\"}");
  const Result<std::string> none = again->resultJson("nobody");
  ASSERT_FALSE(none.ok());
  EXPECT_THAT(none.diagnostics().front().message, HasSubstr("holds no record of nobody"));
}

TEST_F(JournalTest, AFailedAppendLeavesNoPartOfItsLine) {
  {
    Result<Journal> journal = open(false);
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
  }
  const std::string before = readAll(path());
  // A child whose files may not grow past 1000 bytes more (what a full disk does to a write: EFBIG here).
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlim_t limit = static_cast<rlim_t>(before.size() + 1000);
    const rlimit size{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &size);
    Result<Journal> journal = open(true);
    if (!journal.ok()) ::_exit(10);
    report::StudentRecord big = record("b", "k2");
    big.feedback = std::string(4000, 'x');
    const Result<report::StudentRecord> appended = journal->append(big);
    if (appended.ok()) ::_exit(11);
    if (appended.diagnostics().front().message.find("cannot write") == std::string::npos) ::_exit(12);
    if (!journal->append(record("c", "k3")).ok()) ::_exit(13);  // a short one still fits, on its own line
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  Result<Journal> resumed = open(true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_TRUE(resumed->notes().empty()) << "no torn or glued line";
  EXPECT_TRUE(resumed->find("a", "k1").has_value());
  EXPECT_FALSE(resumed->find("b", "k2").has_value());
  EXPECT_TRUE(resumed->find("c", "k3").has_value());
}

}  // namespace
}  // namespace grader::batch
