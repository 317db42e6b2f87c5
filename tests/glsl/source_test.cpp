#include "grader/glsl/source.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace grader::glsl {
namespace {

using ::testing::HasSubstr;

constexpr const char* kPath = "shaders/basicLlumShader.vert";

std::string onlyMessage(const Result<std::string>& result) {
  EXPECT_FALSE(result.ok());
  if (result.ok()) return "";
  EXPECT_EQ(result.diagnostics().size(), 1u);
  EXPECT_EQ(result.diagnostics().front().severity, Severity::Error);
  EXPECT_EQ(result.diagnostics().front().where.file, kPath);
  return result.diagnostics().front().message;
}

int onlyLine(const Result<std::string>& result) {
  return result.ok() ? -1 : result.diagnostics().front().where.line;
}

TEST(PrepareSource, KeepsPlainTextAsItIs) {
  const std::string text = "#version 330 core\nin vec3 vertex;\nvoid main() {}\n";
  const Result<std::string> prepared = prepareSource(text, kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(*prepared, text);
}

TEST(PrepareSource, StripsByteOrderMarkAndTurnsCrlfIntoLf) {
  const Result<std::string> prepared =
      prepareSource("\xEF\xBB\xBF#version 330 core\r\nin vec3 vertex;\r\nvoid main() {}\r\n", kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(*prepared, "#version 330 core\nin vec3 vertex;\nvoid main() {}\n");
}

TEST(PrepareSource, TurnsLoneCarriageReturnsIntoLf) {
  const Result<std::string> prepared = prepareSource("a;\rb;\r\rc;\r\n", kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(*prepared, "a;\nb;\n\nc;\n");
}

TEST(PrepareSource, AcceptsUtf8CommentsInAnyLanguage) {
  const std::string text =
      "// S'assumeix que els vectors que es reben com a paràmetres estan normalitzats\n"
      "// 光の計算 \xF0\x9F\x92\xA1\nvoid main() {}\n";
  const Result<std::string> prepared = prepareSource(text, kPath);
  ASSERT_TRUE(prepared.ok());
  EXPECT_EQ(*prepared, text);
}

TEST(PrepareSource, RejectsEmptyFile) {
  const Result<std::string> prepared = prepareSource("", kPath);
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
  const Result<std::string> prepared = prepareSource("#version 330 core\r\nvoid main()\r\n{\0}\n"s, kPath);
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

TEST(PrepareSource, RejectsLatin1TextNamingTheLine) {
  // "paràmetres" saved as Latin-1: 0xE0 followed by 'm' is not UTF-8.
  const Result<std::string> prepared = prepareSource("#version 330 core\n\n// par\xE0metres\n", kPath);
  EXPECT_EQ(onlyMessage(prepared),
            "shaders/basicLlumShader.vert is not UTF-8 text (line 3 holds bytes that are not UTF-8, as in a "
            "file saved as Latin-1): save the file as UTF-8");
  EXPECT_EQ(onlyLine(prepared), 3);
}

TEST(PrepareSource, RejectsMalformedUtf8Sequences) {
  EXPECT_FALSE(prepareSource("// \xC0\xAF overlong slash\n", kPath).ok());
  EXPECT_FALSE(prepareSource("// \xED\xA0\x80 surrogate\n", kPath).ok());
  EXPECT_FALSE(prepareSource("// \xF4\x90\x80\x80 above U+10FFFF\n", kPath).ok());
  EXPECT_FALSE(prepareSource("// truncated \xE2\x82", kPath).ok());
  EXPECT_FALSE(prepareSource("// lone continuation \x80\n", kPath).ok());
}

TEST(PrepareSource, RejectsFilesLargerThanTheLimit) {
  const std::string huge(kMaxShaderBytes + 1, ' ');
  const Result<std::string> prepared = prepareSource(huge, kPath);
  EXPECT_THAT(onlyMessage(prepared), HasSubstr("shaders/basicLlumShader.vert is too large to be a shader"));
  const std::string largest = "void main() {}" + std::string(kMaxShaderBytes - 14, ' ');
  EXPECT_TRUE(prepareSource(largest, kPath).ok());
}

}  // namespace
}  // namespace grader::glsl
