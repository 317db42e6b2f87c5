#pragma once
// Opens an HTML page in a real browser (Debian's chromium, headless, a fresh profile) as a user would, and
// takes a screenshot: for tests that the page loads, its pictures show and its console has no error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <filesystem>
#include <functional>

#include "tests/e2e/cli_runner.h"
#include "tests/intake/archive_builder.h"

namespace grader::e2e {

struct Screenshot {
  int exitCode = -1;
  std::string console;  ///< chromium's log, console messages included
  OIIO::ImageBuf image;
};

/// Opens `page` in headless chromium with a fresh profile (under `work`) and takes a screenshot of the top
/// `height` pixels of a 1100-pixel-wide window.
inline Screenshot screenshot(const std::filesystem::path& page, const std::filesystem::path& work, int height) {
  const std::filesystem::path png = work / (page.stem().string() + "-screenshot.png");
  const std::filesystem::path log = work / "chromium.log";
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
      "--disable-component-update --disable-sync --user-data-dir=" + shellQuote((work / "profile").string()) +
      " --enable-logging=stderr --v=0 --hide-scrollbars --window-size=1100," + std::to_string(height) +
      " --screenshot=" + shellQuote(png.string()) + " " + shellQuote("file://" + page.string()) + " >" +
      shellQuote(log.string()) + " 2>&1";
  Screenshot shot;
  const int status = std::system(command.c_str());
  shot.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  shot.console = intake::fixtures::readFile(log);
  if (std::filesystem::exists(png)) {
    shot.image.reset(png.string());
    shot.image.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  }
  return shot;
}

/// Pixels of the screenshot for which `match(r, g, b)` holds.
inline std::size_t countPixels(const OIIO::ImageBuf& image, const std::function<bool(float, float, float)>& match) {
  std::size_t count = 0;
  for (OIIO::ImageBuf::ConstIterator<float> p(image); !p.done(); ++p)
    count += match(p[0], p[1], p[2]) ? 1 : 0;
  return count;
}

/// chromium exited cleanly and logged no script or loading error.
inline void expectNoConsoleError(const Screenshot& shot) {
  EXPECT_EQ(shot.exitCode, 0) << shot.console;
  for (const char* error : {"Uncaught", "SyntaxError", "ReferenceError", "Failed to load resource", "Not allowed to load"})
    EXPECT_THAT(shot.console, testing::Not(testing::HasSubstr(error))) << shot.console;
}

}  // namespace grader::e2e
