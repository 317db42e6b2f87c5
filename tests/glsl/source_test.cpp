#include "grader/glsl/source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace grader::glsl {
namespace {

using ::testing::HasSubstr;

constexpr const char* kPath = "shaders/basicLlumShader.vert";

std::string onlyMessage(const Result<PreparedSource>& result) {
  EXPECT_FALSE(result.ok());
  if (result.ok()) return "";
  EXPECT_EQ(result.diagnostics().size(), 1u);
  EXPECT_EQ(result.diagnostics().front().severity, Severity::Error);
  EXPECT_EQ(result.diagnostics().front().where.file, kPath);
  return result.diagnostics().front().message;
}

int onlyLine(const Result<PreparedSource>& result) {
  return result.ok() ? -1 : result.diagnostics().front().where.line;
}

TEST(PrepareSource, KeepsPlainTextAsItIs) {
  const std::string text = "#version 330 core\nin vec3 vertex;\nvoid main() {}\n";
  const Result<PreparedSource> prepared = prepareSource(text, kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->text, text);
}

TEST(PrepareSource, StripsByteOrderMarkAndTurnsCrlfIntoLf) {
  const Result<PreparedSource> prepared =
      prepareSource("\xEF\xBB\xBF#version 330 core\r\nin vec3 vertex;\r\nvoid main() {}\r\n", kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->text, "#version 330 core\nin vec3 vertex;\nvoid main() {}\n");
}

TEST(PrepareSource, TurnsLoneCarriageReturnsIntoLf) {
  const Result<PreparedSource> prepared = prepareSource("a;\rb;\r\rc;\r\n", kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->text, "a;\nb;\n\nc;\n");
}

TEST(PrepareSource, AcceptsUtf8CommentsInAnyLanguage) {
  const std::string text =
      "// S'assumeix que els vectors que es reben com a paràmetres estan normalitzats\n"
      "// 光の計算 \xF0\x9F\x92\xA1\nvoid main() {}\n";
  const Result<PreparedSource> prepared = prepareSource(text, kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->text, text);
}

TEST(PrepareSource, RejectsEmptyFile) {
  const Result<PreparedSource> prepared = prepareSource("", kPath);
  EXPECT_EQ(onlyMessage(prepared), "shaders/basicLlumShader.vert is empty: there is no shader to grade");
  EXPECT_EQ(onlyLine(prepared), 0);
}

TEST(PrepareSource, RejectsFileWithOnlyAByteOrderMark) {
  EXPECT_EQ(onlyMessage(prepareSource("\xEF\xBB\xBF", kPath)),
            "shaders/basicLlumShader.vert is empty: there is no shader to grade");
}

TEST(PrepareSource, RejectsWhitespaceOnlyFile) {
  EXPECT_EQ(onlyMessage(prepareSource(" \r\n\t\n   \n", kPath)),
            "shaders/basicLlumShader.vert holds only blank lines and spaces: there is no shader to grade");
}

TEST(PrepareSource, RejectsBinaryFileNamingTheLineOfTheNulByte) {
  using namespace std::string_literals;
  const Result<PreparedSource> prepared = prepareSource("#version 330 core\r\nvoid main()\r\n{\0}\n"s, kPath);
  EXPECT_EQ(onlyMessage(prepared),
            "shaders/basicLlumShader.vert is not a text file (it holds a NUL byte at line 3): hand in the "
            "shader source, not a compiled or binary file");
  EXPECT_EQ(onlyLine(prepared), 3);
}

TEST(PrepareSource, RejectsSpirvBinaryAsNotText) {
  using namespace std::string_literals;
  const std::string spirvHeader = "\x03\x02\x23\x07\x00\x00\x01\x00"s;
  EXPECT_THAT(onlyMessage(prepareSource(spirvHeader, kPath)), HasSubstr("is not a text file"));
}

TEST(PrepareSource, ReadsLatin1TextWithAWarningNamingTheLine) {
  // "paràmetres" saved as Latin-1: 0xE0 followed by 'm' is not UTF-8.
  const Result<PreparedSource> prepared = prepareSource("#version 330 core\n\n// par\xE0metres\n", kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(prepared->text, "#version 330 core\n\n// par\xC3\xA0metres\n");
  ASSERT_EQ(prepared->warnings.size(), 1u);
  EXPECT_EQ(prepared->warnings[0].severity, Severity::Warning);
  EXPECT_EQ(prepared->warnings[0].message,
            "shaders/basicLlumShader.vert is not UTF-8 text (line 3 holds bytes that are not UTF-8): it was read "
            "as Latin-1");
  EXPECT_EQ(prepared->warnings[0].where.line, 3);
}

TEST(PrepareSource, ValidUtf8HasNoWarning) {
  EXPECT_TRUE(prepareSource("// par\xC3\xA0metres\nvoid main() {}\n", kPath)->warnings.empty());
}

TEST(PrepareSource, MalformedUtf8SequencesAreReadAsLatin1) {
  for (const char* text : {"// \xC0\xAF overlong slash\n", "// \xED\xA0\x80 surrogate\n",
                           "// \xF4\x90\x80\x80 above U+10FFFF\n", "// truncated \xE2\x82",
                           "// lone continuation \x80\n"}) {
    const Result<PreparedSource> prepared = prepareSource(text, kPath);
    ASSERT_TRUE(prepared.ok()) << text;
    EXPECT_EQ(prepared->warnings.size(), 1u) << text;
  }
}

TEST(PrepareSource, RejectsFilesLargerThanTheLimit) {
  const std::string huge(kMaxShaderBytes + 1, ' ');
  const Result<PreparedSource> prepared = prepareSource(huge, kPath);
  EXPECT_THAT(onlyMessage(prepared), HasSubstr("shaders/basicLlumShader.vert is too large to be a shader"));
  const std::string largest = "void main() {}" + std::string(kMaxShaderBytes - 14, ' ');
  EXPECT_TRUE(prepareSource(largest, kPath).ok());
}

}  // namespace
}  // namespace grader::glsl
