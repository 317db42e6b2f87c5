#include "grader/batch/shard.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace grader::batch {
namespace {

using testing::HasSubstr;

TEST(Shard, KOfNIsParsedAndEverythingElseIsExplained) {
  Result<Shard> two = parseShard("2/4");
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(two->index, 2u);
  EXPECT_EQ(two->count, 4u);
  EXPECT_EQ(two->text(), "2/4");
  for (const char* bad : {"0/4", "5/4", "2-4", "2/0", "/4", "2/", "a/b", "2/4x"}) {
    Result<Shard> parsed = parseShard(bad);
    EXPECT_FALSE(parsed.ok()) << bad;
    if (!parsed.ok()) {
      EXPECT_THAT(parsed.diagnostics().front().hint, HasSubstr("--shard K/N")) << bad;
    }
  }
}

TEST(Shard, EveryStudentIsInExactlyOneShardAndTheSharesAreFair) {
  constexpr std::size_t kShards = 4, kStudents = 400;
  std::size_t perShard[kShards] = {};
  for (std::size_t s = 0; s < kStudents; ++s) {
    const std::string id = "student-" + std::to_string(s);
    std::size_t owners = 0;
    for (std::size_t k = 1; k <= kShards; ++k) {
      if (inShard({k, kShards}, id)) {
        ++owners;
        ++perShard[k - 1];
      }
    }
    EXPECT_EQ(owners, 1u) << id;
  }
  for (std::size_t count : perShard) EXPECT_GT(count, kStudents / kShards / 2);
}

TEST(Shard, AStudentsShardIsFixedByTheirIdAlone) {
  // Shards run on different machines and merge later: a student's shard must not change with the machine,
  // the run or who else handed in. These values pin the hash (XXH3-128 of the id) across versions.
  EXPECT_TRUE(inShard({4, 4}, "12345"));
  EXPECT_TRUE(inShard({2, 4}, "alba-phong-skeleton"));
  EXPECT_TRUE(inShard({3, 4}, "Núria"));
  EXPECT_FALSE(inShard({1, 4}, "12345"));
  EXPECT_TRUE(inShard({1, 1}, "anyone"));
}

}  // namespace
}  // namespace grader::batch
