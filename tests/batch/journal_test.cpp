// The journal as a killed batch leaves it: whole lines are kept, a torn last line is cut off.

#include "grader/batch/journal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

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
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  fs::path path() const { return dir / "journal.jsonl"; }
};

TEST_F(JournalTest, ResumingKeepsWhatWasAppended) {
  {
    Result<Journal> journal = Journal::open(path(), false);
    ASSERT_TRUE(journal.ok());
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
    ASSERT_TRUE(journal->append(record("b", "k2")).ok());
  }
  Result<Journal> resumed = Journal::open(path(), true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 2u);
  ASSERT_NE(resumed->find("a", "k1"), nullptr);
  EXPECT_EQ(resumed->find("a", "k1")->student.name, "Name a");
  // A changed submission (another key) is not taken from the journal.
  EXPECT_EQ(resumed->find("a", "other"), nullptr);
  EXPECT_TRUE(resumed->notes().empty());
}

TEST_F(JournalTest, ATornLastLineIsCutOffAndGradedAgain) {
  {
    Result<Journal> journal = Journal::open(path(), false);
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
  }
  const std::string whole = readAll(path());
  std::ofstream(path(), std::ios::app) << report::encodeRecord(record("b", "k2")).substr(0, 40);  // killed mid-write
  Result<Journal> resumed = Journal::open(path(), true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 1u);
  EXPECT_EQ(resumed->find("b", "k2"), nullptr);
  ASSERT_EQ(resumed->notes().size(), 1u);
  EXPECT_THAT(resumed->notes().front().message, HasSubstr("last line was cut off"));
  EXPECT_EQ(readAll(path()), whole);  // the torn bytes are gone before anything is appended
  ASSERT_TRUE(resumed->append(record("b", "k2")).ok());
  Result<Journal> again = Journal::open(path(), true);
  EXPECT_EQ(again->size(), 2u);
  EXPECT_TRUE(again->notes().empty());
}

TEST_F(JournalTest, AnUnreadableLineIsSkippedWithItsLineNumber) {
  std::ofstream(path()) << report::encodeRecord(record("a", "k1")) << "\n{\"garbage\": 1}\n";
  Result<Journal> resumed = Journal::open(path(), true);
  ASSERT_TRUE(resumed.ok());
  EXPECT_EQ(resumed->size(), 1u);
  ASSERT_EQ(resumed->notes().size(), 1u);
  EXPECT_EQ(resumed->notes().front().where.line, 2);
  EXPECT_THAT(resumed->notes().front().message, HasSubstr("graded again"));
}

TEST_F(JournalTest, AFreshRunStartsAnEmptyJournal) {
  {
    Result<Journal> journal = Journal::open(path(), false);
    ASSERT_TRUE(journal->append(record("a", "k1")).ok());
  }
  Result<Journal> fresh = Journal::open(path(), false);
  ASSERT_TRUE(fresh.ok());
  EXPECT_EQ(fresh->size(), 0u);
  EXPECT_EQ(readAll(path()), "");
}

TEST_F(JournalTest, AnUnwritableJournalSaysWhere) {
  Result<Journal> journal = Journal::open(dir / "no-such-folder" / "journal.jsonl", false);
  ASSERT_FALSE(journal.ok());
  EXPECT_THAT(journal.diagnostics().front().message, HasSubstr("cannot open the journal"));
  EXPECT_THAT(journal.diagnostics().front().message, HasSubstr("no-such-folder"));
}

}  // namespace
}  // namespace grader::batch
