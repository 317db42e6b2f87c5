// Which shaders count as the same for sharing a worker run (pipeline/shared_jobs.h): comments and spacing aside,
// every line where it was; anything whose meaning could hang on what normalising removes is not normalised.

#include "grader/pipeline/shared_jobs.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace grader::pipeline {
namespace {

TEST(NormalisedShaderText, CommentsAndSpacingAsideEveryLineStaysWhereItWas) {
  const std::optional<std::string> a = normalisedShaderText("uniform vec3 a;  // la llum\n\nvoid main() {\n  x = a * 2.0;\n}\n");
  const std::optional<std::string> b =
      normalisedShaderText("uniform   vec3 a; /* the light */\n\t\nvoid main() {\n\tx = a * 2.0;   \n}\n");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(*a, "uniform vec3 a;\n\nvoid main() {\nx=a*2.0;\n}\n");
  EXPECT_EQ(normalisedShaderText("x = a * 2.0;\n"), normalisedShaderText("x=a*2.0;\n"));
  // A block comment over three lines leaves its lines: what follows keeps its line number.
  EXPECT_EQ(normalisedShaderText("/* one\ntwo\nthree */ int x;\n"), "\x01\n\x01\nint x;\n");
  // A comment between two tokens keeps them apart.
  EXPECT_EQ(normalisedShaderText("a/**/b\n"), "a b\n");
}

TEST(NormalisedShaderText, DifferentCodeOrLinesStayDifferent) {
  EXPECT_NE(normalisedShaderText("x = a * 2.0;\n"), normalisedShaderText("x = a * 3.0;\n"));
  EXPECT_NE(normalisedShaderText("x = a;\ny = b;\n"), normalisedShaderText("// added\nx = a;\ny = b;\n"));
  EXPECT_NE(normalisedShaderText("x = ab;\n"), normalisedShaderText("x = a b;\n"));
  EXPECT_NE(normalisedShaderText("x = a - -b;\n"), normalisedShaderText("x = a--b;\n"));
  EXPECT_NE(normalisedShaderText("y = 1 .5;\n"), normalisedShaderText("y = 1.5;\n"));
  // In a directive spacing can matter: a function-like macro is not an object-like one.
  EXPECT_NE(normalisedShaderText("#define F(x) x\n"), normalisedShaderText("#define F (x) x\n"));
}

TEST(NormalisedShaderText, WhatNormalisingCouldChangeTheMeaningOfIsLeftAlone) {
  EXPECT_FALSE(normalisedShaderText("x = 1; // continued \\\ny = 2;\n"));  // a comment continued onto the next line
  EXPECT_FALSE(normalisedShaderText("#define A 1 \\\n  + 2\n"));           // a line continuation
  EXPECT_FALSE(normalisedShaderText("x = 1; \\   \ny = 2;\n"));             // not one, until spaces are trimmed
  EXPECT_FALSE(normalisedShaderText("x = 1; /* never closed\n"));
  EXPECT_FALSE(normalisedShaderText("x = 1;\r\n"));                           // the grader warns about what it reads
  EXPECT_FALSE(normalisedShaderText("// Llum \xe0mbient\nx = 1;\n"));        // Latin-1: read with a warning
  EXPECT_FALSE(normalisedShaderText("\xEF\xBB\xBFx = 1;\n"));
  EXPECT_FALSE(normalisedShaderText(std::string_view("x = 1;\0", 7)));
  EXPECT_TRUE(normalisedShaderText("// Llum \xc3\xa0mbient (UTF-8)\nx = 1;\n"));
  // UTF-8 as the worker reads it: an overlong form or a surrogate is read as Latin-1, with a warning.
  EXPECT_FALSE(normalisedShaderText("// \xc0\xafx\nx = 1;\n"));
  EXPECT_FALSE(normalisedShaderText("// \xed\xa0\x80\nx = 1;\n"));
  // glslang takes a form feed for a bad token, not for spacing.
  EXPECT_FALSE(normalisedShaderText("vec3\fc;\n"));
  // Nothing but comments: the worker tells an empty file from a file of comments.
  EXPECT_FALSE(normalisedShaderText("// TODO\n"));
  EXPECT_FALSE(normalisedShaderText(""));
}

TEST(NormalisedShaderText, AlmostTheSameButNotInMeaningStaysDifferent) {
  // A line break inside a comment does not end a directive.
  EXPECT_NE(normalisedShaderText("#define L /*\n*/ (x)\nL;\n"), normalisedShaderText("#define L\n(x)\nL;\n"));
  // A float exponent is one token: `1e - 5` is an error, `1e-5` a number.
  EXPECT_NE(normalisedShaderText("float f = 1e - 5;\n"), normalisedShaderText("float f = 1e-5;\n"));
  EXPECT_NE(normalisedShaderText("float f = 1e- 5;\n"), normalisedShaderText("float f = 1e-5;\n"));
  EXPECT_EQ(normalisedShaderText("float f = 1e-5 ;\n"), normalisedShaderText("float f=1e-5;\n"));
  EXPECT_EQ(normalisedShaderText("x = 1 - 2;\n"), normalisedShaderText("x=1-2;\n"));
}

/// A run that reports who made it.
sandbox::WorkerRun finishedRun(const std::string& by) {
  sandbox::WorkerRun run;
  run.exit = sandbox::WorkerExit::Finished;
  run.detail = by;
  return run;
}

TEST(SharedJobs, DifferentSubmissionsRunAtTheSameTime) {
  // Two submissions with shaders of their own, graded by two threads: each thread's run waits until the other's
  // has begun, so one that waited for the other to finish would never end (the wait gives up at 20 s).
  SharedJobs jobs({std::string("a"), std::string("b")});
  std::mutex mutex;
  std::condition_variable changed;
  int running = 0;
  bool overlapped = true;
  const auto runAlone = [&](const std::string& by) {
    std::unique_lock<std::mutex> lock(mutex);
    ++running;
    changed.notify_all();
    overlapped = changed.wait_for(lock, std::chrono::seconds(20), [&] { return running == 2; }) && overlapped;
    return finishedRun(by);
  };
  bool sharedA = false, sharedB = false;
  std::thread a([&] { jobs.run(std::string("a"), {}, [&] { return runAlone("a"); }, sharedA); });
  std::thread b([&] { jobs.run(std::string("b"), {}, [&] { return runAlone("b"); }, sharedB); });
  a.join();
  b.join();
  EXPECT_TRUE(overlapped);
  EXPECT_FALSE(sharedA || sharedB);
}

TEST(SharedJobs, ASecondIdenticalSubmissionGetsTheFirstsRunAndAFailedRunIsNotShared) {
  SharedJobs jobs({std::string("a"), std::string("a"), std::string("a"), std::string("alone")});
  bool shared = true;
  EXPECT_EQ(jobs.run(std::string("a"), {}, [] { return finishedRun("first"); }, shared).detail, "first");
  EXPECT_FALSE(shared);
  int calls = 0;
  EXPECT_EQ(jobs.run(std::string("a"), {}, [&] { ++calls; return finishedRun("second"); }, shared).detail, "first");
  EXPECT_TRUE(shared);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(jobs.sharedSubmissions(), 1u);
  // Another request of the same shaders (a picture job) is its own run.
  sandbox::WorkerRequest pictures;
  pictures.pictureSize = 128;
  EXPECT_EQ(jobs.run(std::string("a"), pictures, [] { return finishedRun("pictures"); }, shared).detail, "pictures");
  // A submission nobody else has is run, never shared, and nothing of it is kept.
  EXPECT_EQ(jobs.run(std::string("alone"), {}, [] { return finishedRun("alone"); }, shared).detail, "alone");
  EXPECT_FALSE(shared);

  SharedJobs failing({std::string("t"), std::string("t")});
  const auto timedOut = [] {
    sandbox::WorkerRun run;
    run.exit = sandbox::WorkerExit::TimedOut;
    return run;
  };
  EXPECT_EQ(failing.run(std::string("t"), {}, timedOut, shared).exit, sandbox::WorkerExit::TimedOut);
  EXPECT_EQ(failing.run(std::string("t"), {}, [] { return finishedRun("own"); }, shared).detail, "own");
  EXPECT_FALSE(shared);
}

}  // namespace
}  // namespace grader::pipeline
