// Names from a download as the outputs use them: valid UTF-8, and folder names that never collide.

#include "grader/core/file_name.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

namespace grader {
namespace {

using testing::EndsWith;
using testing::MatchesRegex;
using testing::StartsWith;

TEST(ValidUtf8, LeavesWellFormedTextAlone) {
  for (const char* text : {"", "Anna Puig", "Núria Vidal Roca", "日本語", "\xF0\x9F\x98\x80"}) {
    EXPECT_TRUE(isValidUtf8(text)) << text;
    EXPECT_EQ(validUtf8(text), text);
  }
}

TEST(ValidUtf8, ReplacesEachIllFormedSequenceByOneReplacementCharacter) {
  EXPECT_EQ(validUtf8("Jos\xe9"), "Jos\xEF\xBF\xBD");                 // Latin-1
  EXPECT_EQ(validUtf8("a\xC3"), "a\xEF\xBF\xBD");                    // cut short
  EXPECT_EQ(validUtf8("\xE2\x82x"), "\xEF\xBF\xBDx");                // a maximal subpart, then ASCII
  EXPECT_EQ(validUtf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");      // overlong '/'
  EXPECT_EQ(validUtf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // a surrogate
  EXPECT_FALSE(isValidUtf8("\xF4\x90\x80\x80"));                      // above U+10FFFF
  EXPECT_TRUE(isValidUtf8(validUtf8("\xff\xfe x \xc3\x28")));
}

TEST(SafeFileName, KeepsSafeNames) {
  for (const char* name : {"12345", "anna", "Núria Vidal Roca", "eva_x", "lab 3 (final)"})
    EXPECT_EQ(safeFileName(name), name);
}

TEST(SafeFileName, MakesTheOthersSafeWithAHashSoThatNoTwoCollide) {
  const std::string backslash = safeFileName("eva\\x");
  EXPECT_THAT(backslash, MatchesRegex("eva_x~[0-9a-f]{12}"));
  EXPECT_NE(backslash, safeFileName("eva_x"));
  EXPECT_NE(safeFileName("eva/x"), backslash);
  EXPECT_THAT(safeFileName(""), StartsWith("~"));
  EXPECT_THAT(safeFileName("."), StartsWith("_~"));
  EXPECT_THAT(safeFileName(".."), StartsWith("_.~"));
  EXPECT_THAT(safeFileName("a\nb"), StartsWith("a_b~"));
  EXPECT_THAT(safeFileName("Jos\xe9"), StartsWith("Jos_~"));
  // A name that looks like a made one is made too, so a kept name can never equal a made one.
  const std::string lookalike = "eva_x~" + backslash.substr(backslash.size() - 12);
  EXPECT_NE(safeFileName(lookalike), lookalike);
  EXPECT_NE(safeFileName(lookalike), backslash);
}

TEST(SafeFileName, BoundsTheLengthAtACharacterBoundary) {
  std::string longName;
  for (int i = 0; i < 100; ++i) longName += "ñ";  // 200 bytes
  const std::string made = safeFileName(longName);
  EXPECT_LE(made.size(), kMaxFileNameBytes);
  EXPECT_TRUE(isValidUtf8(made));
  EXPECT_NE(safeFileName(longName + "a"), made);
  std::set<std::string> names;
  for (int i = 0; i < 1000; ++i) names.insert(safeFileName(std::string(300, 'x') + std::to_string(i)));
  EXPECT_EQ(names.size(), 1000u);
}

TEST(SafeFileName, IsTheSameInEveryRun) {
  // Pinned: shards and merge, a resumed run and a new one must all name a student's folder alike (FNV-1a of
  // the id, not std::hash, which may differ between builds).
  EXPECT_EQ(safeFileName("eva\\x"), "eva_x~f800656804c5");
}

}  // namespace
}  // namespace grader
