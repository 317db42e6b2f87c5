// The output folder as a hostile or careless environment leaves it: a second run, links planted in it,
// temporary files of a killed run.

#include "grader/batch/output_folder.h"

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

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class OutputFolderTest : public testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("output-folder-test-" + std::to_string(::getpid()) + "-" +
           testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  fs::path out() const { return dir / "out"; }
};

TEST_F(OutputFolderTest, AFileWrittenInPiecesIsTheirConcatenationAndAFailedProducerLeavesTheOldFile) {
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  const auto pieces = [](const OutputFolder::PieceSink& put) -> Result<Done> {
    for (const char* piece : {"first ", "second ", "third\n"})
      if (Result<Done> done = put(piece); !done) return done;
    return Done{};
  };
  ASSERT_TRUE(folder->writeFileInPieces("results.json", pieces).ok());
  EXPECT_EQ(readAll(out() / "results.json"), "first second third\n");

  const Result<Done> failed = folder->writeFileInPieces("results.json", [](const OutputFolder::PieceSink& put) -> Result<Done> {
    if (Result<Done> done = put("half of a new file"); !done) return done;
    return fail("the journal could not be read back");
  });
  ASSERT_FALSE(failed.ok());
  EXPECT_THAT(failed.diagnostics().front().message, HasSubstr("could not be read back"));
  EXPECT_EQ(readAll(out() / "results.json"), "first second third\n") << "readers see the old file, never a part";
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(out())) ++entries;
  EXPECT_EQ(entries, 2u) << "no temporary file is left beside it (only results.json and the lock)";
}

TEST_F(OutputFolderTest, ASecondRunIsRefusedNamingTheFirstOnesPid) {
  Result<OutputFolder> first = OutputFolder::open(out());
  ASSERT_TRUE(first.ok());
  Result<OutputFolder> second = OutputFolder::open(out());
  ASSERT_FALSE(second.ok());
  EXPECT_THAT(second.diagnostics().front().message,
              HasSubstr("another grader run (pid " + std::to_string(::getpid()) + ") is using the output folder " +
                        out().string()));
  EXPECT_THAT(second.diagnostics().front().hint, HasSubstr("give this run another --out"));
}

TEST_F(OutputFolderTest, TheLockGoesWithTheRun) {
  { ASSERT_TRUE(OutputFolder::open(out()).ok()); }
  EXPECT_TRUE(OutputFolder::open(out()).ok());
}

TEST_F(OutputFolderTest, AFileLinkPlantedInTheFolderIsReplacedNeverWrittenThrough) {
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_directories(out());
  fs::create_symlink(victim, out() / "gradebook.csv");
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  ASSERT_TRUE(folder->writeFile("gradebook.csv", "new\n").ok());
  EXPECT_EQ(readAll(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(out() / "gradebook.csv"));
  EXPECT_EQ(readAll(out() / "gradebook.csv"), "new\n");
}

TEST_F(OutputFolderTest, AFolderLinkPlantedInTheFolderIsRefusedByName) {
  const fs::path elsewhere = dir / "elsewhere";
  fs::create_directories(elsewhere);
  fs::create_directories(out());
  fs::create_directory_symlink(elsewhere, out() / "students");
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  const Result<Done> written = folder->writeFile("students/anna/report.txt", "report");
  ASSERT_FALSE(written.ok());
  EXPECT_THAT(written.diagnostics().front().message, HasSubstr((out() / "students").string() + " is a symbolic link"));
  EXPECT_TRUE(fs::is_empty(elsewhere));
  EXPECT_FALSE(folder->realFolder("students").ok());
  EXPECT_FALSE(folder->openForAppend("students/x", false).ok());
}

TEST_F(OutputFolderTest, RemovingATreeRemovesLinksInsideButNotWhatTheyPointTo) {
  const fs::path keep = dir / "keep";
  fs::create_directories(keep);
  std::ofstream(keep / "file.txt") << "kept";
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  ASSERT_TRUE(folder->writeFile("students/old/report.txt", "old").ok());
  fs::create_directory_symlink(keep, out() / "students" / "old" / "link");
  ASSERT_TRUE(folder->removeTree("students/old").ok());
  EXPECT_FALSE(fs::exists(out() / "students" / "old"));
  EXPECT_EQ(readAll(keep / "file.txt"), "kept");
}

TEST_F(OutputFolderTest, LeftoverTemporariesOfAKilledRunAreRemoved) {
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  std::ofstream(out() / ".gradebook.csv.tmp-12345-12345") << "half";
  std::ofstream(out() / "notes.txt") << "the instructor's";
  folder->removeLeftoverTemporaries("");
  EXPECT_FALSE(fs::exists(out() / ".gradebook.csv.tmp-12345-12345"));
  EXPECT_TRUE(fs::exists(out() / "notes.txt"));
}

TEST_F(OutputFolderTest, AFifoInTheJournalsPlaceDoesNotBlock) {
  Result<OutputFolder> folder = OutputFolder::open(out());
  ASSERT_TRUE(folder.ok());
  ASSERT_EQ(::mkfifo((out() / "journal.jsonl").c_str(), 0644), 0);
  const Result<UniqueFd> fd = folder->openForAppend("journal.jsonl", false);
  ASSERT_FALSE(fd.ok());
  const Result<std::optional<std::string>> read = folder->readFile("journal.jsonl");
  ASSERT_FALSE(read.ok());
  EXPECT_THAT(read.diagnostics().front().message, HasSubstr("is not a regular file"));
}

}  // namespace
}  // namespace grader::batch
