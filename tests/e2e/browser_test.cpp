// The HTML reports opened in a real browser (Debian's chromium, headless), as a student and an instructor
// open them: the page loads, the embedded pictures show, and the console reports no error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/e2e/browser.h"
#include "tests/e2e/cli_runner.h"
#include "tests/intake/archive_builder.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using intake::fixtures::readFile;
using testing::HasSubstr;
using testing::Not;

const fs::path kSamples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";

class Browser : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    root = new intake::fixtures::TempFolder("browser-e2e");
    fs::create_directories(root->path() / "class");
    for (const char* student : {"alba-phong-skeleton", "gina-l-not-normalised", "eva-compile-error"})
      fs::copy(kSamples / student, root->path() / "class" / student, fs::copy_options::recursive);
    // A student whose comment tries to run a script in the instructor's browser.
    const fs::path evil = root->path() / "class" / "mallory" / "shaders" / "basicLlumShader.vert";
    fs::create_directories(evil.parent_path());
    intake::fixtures::writeFile(
        evil, "// <script>document.title='owned'; throw new Error('owned');</script>\n" +
                  readFile(kSamples / "gina-l-not-normalised" / "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert"));
    graded = new CliRun(runGrader("grade " + shellQuote((root->path() / "class").string()) + " -q --out " +
                                  shellQuote((root->path() / "out").string())));
  }
  static void TearDownTestSuite() {
    delete graded;
    delete root;
  }
  static intake::fixtures::TempFolder* root;
  static CliRun* graded;
};
intake::fixtures::TempFolder* Browser::root = nullptr;
CliRun* Browser::graded = nullptr;

TEST_F(Browser, AStudentsReportLoadsWithItsPictures) {
  ASSERT_EQ(graded->exitCode, 0) << graded->err;
  const fs::path page = root->path() / "out" / "students" / "gina-l-not-normalised" / "report.html";
  const Screenshot shot = screenshot(page, root->path(), 2400);
  expectNoConsoleError(shot);
  ASSERT_TRUE(shot.image.initialized()) << "no screenshot";
  // The reference pictures' red plastic sphere and blue wall appear only if the embedded PNGs were decoded.
  EXPECT_GT(countPixels(shot.image, [](float r, float g, float b) { return r > 0.45f && g < 0.2f && b < 0.2f; }), 1000u);
  EXPECT_GT(countPixels(shot.image, [](float r, float g, float b) { return b > 0.45f && r < 0.3f && g < 0.3f; }), 5000u);
  // The unnormalised L makes NaNs on the shiny wall: magenta in the student's picture.
  EXPECT_GT(countPixels(shot.image, [](float r, float g, float b) { return r > 0.9f && g < 0.1f && b > 0.9f; }), 1000u);
}

TEST_F(Browser, CheckWritesTheSameReportForOneStudent) {
  const fs::path page = root->path() / "check-report.html";
  const CliRun run = runGrader("check " + shellQuote((kSamples / "gina-l-not-normalised").string()) + " --format html=" +
                               shellQuote(page.string()) + " --format text");
  EXPECT_EQ(run.exitCode, 1) << run.err;  // graded, criteria failed
  EXPECT_THAT(run.out, HasSubstr("L is not normalised"));
  const std::string html = readFile(page);
  EXPECT_THAT(html, HasSubstr("<h2>Pictures</h2>"));
  EXPECT_THAT(html, HasSubstr("<b>L is not normalised</b>"));
  const Screenshot shot = screenshot(page, root->path(), 1800);
  expectNoConsoleError(shot);
  ASSERT_TRUE(shot.image.initialized()) << "no screenshot";
  EXPECT_GT(countPixels(shot.image, [](float r, float g, float b) { return b > 0.45f && r < 0.3f && g < 0.3f; }), 5000u);
}

TEST_F(Browser, AScriptInAStudentsShaderStaysText) {
  ASSERT_EQ(graded->exitCode, 0) << graded->err;
  const fs::path page = root->path() / "out" / "students" / "mallory" / "report.html";
  EXPECT_THAT(readFile(page), HasSubstr("// &lt;script&gt;document.title="));
  const Screenshot shot = screenshot(page, root->path(), 1200);
  expectNoConsoleError(shot);
  EXPECT_THAT(shot.console, Not(HasSubstr("owned")));
}

TEST_F(Browser, TheClassSummaryLoadsWithItsCharts) {
  ASSERT_EQ(graded->exitCode, 0) << graded->err;
  const fs::path page = root->path() / "out" / "summary.html";
  const std::string html = readFile(page);
  EXPECT_THAT(html, HasSubstr("href=\"students/gina-l-not-normalised/report.html\""));
  const Screenshot shot = screenshot(page, root->path(), 1600);
  expectNoConsoleError(shot);
  ASSERT_TRUE(shot.image.initialized()) << "no screenshot";
  // The charts' bars (#5b7fbf).
  EXPECT_GT(countPixels(shot.image, [](float r, float g, float b) {
              return std::abs(r - 0.357f) < 0.03f && std::abs(g - 0.498f) < 0.03f && std::abs(b - 0.749f) < 0.03f;
            }),
            1000u);
}

}  // namespace
}  // namespace grader::e2e
