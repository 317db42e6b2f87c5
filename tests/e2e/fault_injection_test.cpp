// Fault injection (issue 13): a class is graded while faults strike it at random moments, as a real machine's
// would: a worker killed from outside (what the kernel's out-of-memory killer does), the output folder's disk
// filled, a student's files made unreadable, a second run started into the same folder, the grader itself
// killed. Then every fault is removed and the run resumed with --resume: the gradebook (and results.json) must
// equal an undisturbed run's, byte for byte. None of the faults may become a student's grade.
//
// Seeded: GRADER_FAULT_SEED (default below) picks every fault and moment; the seed and each fault are printed,
// so a failure can be replayed. The disk is a small tmpfs the test mounts (as root, in a mount namespace of its
// own, so nothing outlives the test); the grader runs as nobody, so that revoked permissions apply to it. A test
// that cannot mount fails, saying why: it needs root, as CI has.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <thread>

#include "tests/e2e/cli_runner.h"
#include "tests/e2e/grader_process.h"
#include "tests/intake/archive_builder.h"
#include "tests/unprivileged.h"

namespace grader::e2e {
namespace {

namespace fs = std::filesystem;
using intake::fixtures::readFile;
using testing::HasSubstr;

const fs::path kSamples = fs::path(GRADER_SOURCE_DIR) / "submissions-sample";
constexpr std::uint32_t kDefaultSeed = 20261215;
constexpr std::size_t kFaultsWanted = 50;      ///< at least this many faults injected while runs were going
constexpr std::size_t kFaultsPerRound = 5;
constexpr std::size_t kMaxRounds = 40;         ///< a bound in case runs end before their faults strike
constexpr auto kHangGuard = std::chrono::seconds(600);  // far above any run: only a hung grader reaches it

/// Mounts a tmpfs of `size` (e.g. "16m") at `where`, owned by the user the grader runs as, in a mount namespace of
/// this test's own (unshared once): it goes with the test process however that ends. "" when done, else why not.
std::string mountTmpfs(const fs::path& where, const std::string& size) {
  static bool unshared = false;  // a test process makes one namespace; its later mounts go there too
  if (!unshared) {
    if (::unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      return std::string("making / private: ") + std::strerror(errno);
    unshared = true;
  }
  fs::create_directories(where);
  const std::string options = "size=" + size + ",mode=0755,uid=" + std::to_string(testing_support::kNobodyUid) +
                              ",gid=" + std::to_string(testing_support::kNobodyGid);
  if (::mount("tmpfs", where.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0)
    return "mount -t tmpfs -o " + options + " tmpfs " + where.string() + ": " + std::strerror(errno);
  return "";
}

std::string cannotMount(const std::string& why) {
  return "cannot mount the small disk this test fills (" + why +
         "): the fault-injection test needs root (CI runs as root); run it as root";
}

/// Fills the disk `file` is on, to its last byte.
void fillDisk(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (fd < 0) return;
  const std::string block(1 << 20, 'x');
  for (const std::size_t size : {block.size(), std::size_t{4096}, std::size_t{1}}) {
    while (::write(fd, block.data(), size) > 0) {
    }
  }
  ::close(fd);
}

/// A class of seven laid out like real ones: Qt project folders taken as they are, and archives intake unpacks.
void makeClass(const fs::path& folder) {
  using intake::fixtures::file;
  const auto copy = [&](const std::string& sample, const std::string& as) {
    fs::copy(kSamples / sample, folder / as, fs::copy_options::recursive);
    fs::remove(folder / as / "expected.json");
  };
  fs::create_directories(folder);
  copy("alba-phong-skeleton", "anna");
  copy("gina-l-not-normalised", "bernat");
  copy("ferran-normal-matrix-no-inverse", "carla");
  copy("hugo-light-not-in-eye-space", "eva");
  copy("eva-compile-error", "ferran");
  const std::string project = "Lab3-Illuminacio/shaders/basicLlumShader.vert";
  intake::fixtures::writeArchive(folder / "dani.zip", intake::fixtures::ArchiveFormat::Zip,
                                 {file(project, readFile(kSamples / "bernat-phong-compact" / "IDI Lab 3 (entrega)" /
                                                         "shaders" / "basicLlumShader.vert")),
                                  file("Lab3-Illuminacio/notes.txt", "my notes")});
  intake::fixtures::writeArchive(folder / "gina.tar.gz", intake::fixtures::ArchiveFormat::TarGz,
                                 {file(project, readFile(kSamples / "irene-l-reversed" / project))});
}

/// What the class's files are, for revoking: each student's folder, its shaders folder and shader, and archives.
std::vector<fs::path> revocable(const fs::path& classFolder) {
  std::vector<fs::path> paths;
  for (const char* name : {"anna", "bernat", "carla", "eva", "ferran"}) {
    paths.push_back(classFolder / name);
    paths.push_back(classFolder / name / "Lab3-Illuminacio" / "shaders");
    paths.push_back(classFolder / name / "Lab3-Illuminacio" / "shaders" / "basicLlumShader.vert");
  }
  paths.push_back(classFolder / "dani.zip");
  paths.push_back(classFolder / "gina.tar.gz");
  return paths;
}

enum class Fault { KillWorker, FillDisk, Revoke, ConcurrentRun, KillGrader };
const char* faultName(Fault fault) {
  switch (fault) {
    case Fault::KillWorker: return "kill a worker (SIGKILL from outside)";
    case Fault::FillDisk: return "fill the output folder's disk";
    case Fault::Revoke: return "revoke the permissions of";
    case Fault::ConcurrentRun: return "start a second run into the same folder";
    case Fault::KillGrader: return "kill a grader run (SIGKILL)";
  }
  return "?";
}

class FaultInjection : public testing::Test {
 protected:
  FaultInjection() : temp_("fault-injection") {
    fs::permissions(temp_.path(), fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec);
  }
  const fs::path& root() const { return temp_.path(); }
  static std::string grade(const fs::path& input, const fs::path& out, const std::string& more = "") {
    return "grade " + shellQuote(input.string()) + " -q --no-html --workers 2 --out " + shellQuote(out.string()) +
           " " + more;
  }

 private:
  intake::fixtures::TempFolder temp_;
};

TEST_F(FaultInjection, AFullDiskIsNeverAStudentsGrade) {
  const GraderCommand grader(true);
  const fs::path classFolder = root() / "class";
  fs::create_directories(classFolder);
  using intake::fixtures::file;
  const std::string shader = readFile(kSamples / "alba-phong-skeleton" / "Lab3-Illuminacio" / "shaders" /
                                      "basicLlumShader.vert");
  intake::fixtures::writeArchive(classFolder / "anna.zip", intake::fixtures::ArchiveFormat::Zip,
                                 {file("shaders/basicLlumShader.vert", shader),
                                  file("video.bin", intake::fixtures::randomBytes(6 << 20))});
  intake::fixtures::writeFile(classFolder / "bernat" / "shaders" / "basicLlumShader.vert", shader);
  testing_support::handOver(root());
  const CliRun reference = grader.run(grade(classFolder, root() / "reference"));
  ASSERT_EQ(reference.exitCode, 0) << reference.err;

  const fs::path disk = root() / "disk";
  const std::string mounted = mountTmpfs(disk, "4m");
  ASSERT_EQ(mounted, "") << cannotMount(mounted);
  const fs::path out = disk / "out";
  // The class limit above the disk's size: the disk fills before it.
  const CliRun full = grader.run(grade(classFolder, out, "--max-class-mib 64"));
  EXPECT_EQ(full.exitCode, 2) << full.err;
  const std::string gradebook = readFile(out / "gradebook.csv");
  EXPECT_THAT(gradebook, HasSubstr("\nanna,anna,,10.00,")) << "an empty grade, not refused, not a zero";
  EXPECT_THAT(gradebook, HasSubstr("\nbernat,bernat,10.00,10.00,"));
  EXPECT_THAT(full.out, HasSubstr("anna: cannot write " + (out / "intake").string()));
  EXPECT_THAT(full.out, HasSubstr("(No space left on device): free some disk space (or give another --out), then run "
                                  "again with --resume"));
  EXPECT_THAT(readFile(out / "students" / "anna" / "report.txt"),
              HasSubstr("the grader could not unpack your submission (its disk was full): this is not a problem of "
                        "your work, and it will be graded again"));

  // A disk full from the start: nothing is written, the reason says so.
  ASSERT_EQ(::mount(nullptr, disk.c_str(), nullptr, MS_REMOUNT | MS_NOSUID | MS_NODEV, "size=64m"), 0)
      << std::strerror(errno);
  fillDisk(disk / "filler");
  const CliRun noRoom = grader.run(grade(classFolder, disk / "second"));
  EXPECT_EQ(noRoom.exitCode, 2);
  EXPECT_THAT(noRoom.err, HasSubstr("No space left on device"));
  EXPECT_THAT(noRoom.err, HasSubstr("free some disk space"));
  fs::remove(disk / "filler");

  const CliRun resumed = grader.run(grade(classFolder, out, "--resume --max-class-mib 64"));
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(readFile(out / "gradebook.csv"), readFile(root() / "reference" / "gradebook.csv"));
  ::umount2(disk.c_str(), MNT_DETACH);
}

TEST_F(FaultInjection, RandomFaultsDuringAClassRunNeverChangeTheGradebook) {
  std::uint32_t seed = kDefaultSeed;
  if (const char* given = std::getenv("GRADER_FAULT_SEED"); given != nullptr && *given != '\0')
    seed = static_cast<std::uint32_t>(std::strtoul(given, nullptr, 10));
  std::cout << "fault injection: seed " << seed << " (replay with GRADER_FAULT_SEED=" << seed << ")\n";
  RecordProperty("seed", std::to_string(seed));
  std::mt19937 random(seed);

  const GraderCommand grader(true);
  const fs::path classFolder = root() / "class";
  makeClass(classFolder);
  testing_support::handOver(root());
  const CliRun reference = grader.run(grade(classFolder, root() / "reference"));
  ASSERT_EQ(reference.exitCode, 0) << reference.err;
  const std::string referenceGradebook = readFile(root() / "reference" / "gradebook.csv");
  const std::string referenceResults = readFile(root() / "reference" / "results.json");
  ASSERT_THAT(referenceGradebook, HasSubstr("\nanna,anna,10.00,10.00,"));

  const fs::path disk = root() / "disk";
  const std::string mounted = mountTmpfs(disk, "24m");
  ASSERT_EQ(mounted, "") << cannotMount(mounted);

  const std::vector<fs::path> targets = revocable(classFolder);
  std::size_t injected = 0, rounds = 0;
  std::map<Fault, std::size_t> byKind;
  const auto started = std::chrono::steady_clock::now();
  while (injected < kFaultsWanted && rounds < kMaxRounds) {
    ++rounds;
    const fs::path out = disk / ("round-" + std::to_string(rounds));
    std::vector<std::unique_ptr<BackgroundRun>> runs;
    std::vector<fs::path> revoked;
    bool filled = false;
    std::ostringstream log;
    log << "round " << rounds << ":";
    runs.push_back(std::make_unique<BackgroundRun>(grader, grade(classFolder, out), root() / "run-1.err"));

    const auto anyRunning = [&] {
      bool any = false;
      for (auto& run : runs) any = run->running() || any;
      return any;
    };
    const auto liveWorkers = [&] {
      std::vector<pid_t> workers;
      for (auto& run : runs)
        if (run->running())
          for (const pid_t w : childrenNamed(run->pid(), "grader-worker")) workers.push_back(w);
      return workers;
    };
    // Faults strike once grading has begun (a worker is up), at random moments after that.
    const auto begun = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (anyRunning() && liveWorkers().empty() && std::chrono::steady_clock::now() < begun)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (std::size_t f = 0; f < kFaultsPerRound; ++f) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(10, 400)(random)));
      if (!anyRunning()) break;  // the faults are struck while a run goes: the rest of this round's are not
      static constexpr std::array<Fault, 10> kWeighted{Fault::KillWorker,    Fault::KillWorker, Fault::KillWorker,
                                                       Fault::KillWorker,    Fault::FillDisk,   Fault::Revoke,
                                                       Fault::Revoke,        Fault::ConcurrentRun,
                                                       Fault::ConcurrentRun, Fault::KillGrader};
      const Fault fault = kWeighted[std::uniform_int_distribution<std::size_t>(0, kWeighted.size() - 1)(random)];
      std::string what;
      switch (fault) {
        case Fault::KillWorker: {
          // A worker replaced a moment ago may not be up yet: wait a little for one.
          std::vector<pid_t> workers = liveWorkers();
          for (int wait = 0; workers.empty() && wait < 250 && anyRunning(); ++wait) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            workers = liveWorkers();
          }
          if (workers.empty()) continue;
          const pid_t victim = workers[std::uniform_int_distribution<std::size_t>(0, workers.size() - 1)(random)];
          if (::kill(victim, SIGKILL) != 0) continue;
          what = "worker " + std::to_string(victim);
          break;
        }
        case Fault::FillDisk:
          if (filled) continue;
          fillDisk(disk / "filler");
          filled = true;
          break;
        case Fault::Revoke: {
          const fs::path target = targets[std::uniform_int_distribution<std::size_t>(0, targets.size() - 1)(random)];
          if (std::find(revoked.begin(), revoked.end(), target) != revoked.end()) continue;
          fs::permissions(target, fs::perms::none);
          revoked.push_back(target);
          what = target.lexically_relative(classFolder).string();
          break;
        }
        case Fault::ConcurrentRun:
          runs.push_back(std::make_unique<BackgroundRun>(grader, grade(classFolder, out),
                                                         root() / ("run-" + std::to_string(runs.size() + 1) + ".err")));
          what = "pid " + std::to_string(runs.back()->pid());
          break;
        case Fault::KillGrader: {
          std::vector<BackgroundRun*> live;
          for (auto& run : runs)
            if (run->running()) live.push_back(run.get());
          if (live.empty()) continue;
          BackgroundRun* victim = live[std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(random)];
          ::kill(victim->pid(), SIGKILL);
          what = "pid " + std::to_string(victim->pid());
          break;
        }
      }
      ++injected;
      ++byKind[fault];
      log << " [" << faultName(fault) << (what.empty() ? "" : " " + what) << "]";
    }
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const int code = runs[r]->wait(kHangGuard);
      const std::string err = readFile(root() / ("run-" + std::to_string(r + 1) + ".err"));
      // A run that found the folder locked says who holds it; no run may hang or die of anything but our SIGKILL.
      if (code == 2 && err.find("is using the output folder") != std::string::npos) {
        EXPECT_THAT(err, HasSubstr("another grader run (pid ")) << log.str();
      }
      log << " run " << r + 1 << ": exit " << code << ";";
    }

    // Every fault removed, then one resume.
    std::error_code ec;
    fs::remove(disk / "filler", ec);
    for (const fs::path& path : revoked) {
      fs::permissions(path, fs::is_directory(path) ? fs::perms::owner_all | fs::perms::others_read | fs::perms::others_exec
                                                   : fs::perms::owner_read | fs::perms::owner_write | fs::perms::others_read);
    }
    const CliRun resumed = grader.run(grade(classFolder, out, "--resume"));
    std::cout << log.str() << " resume: exit " << resumed.exitCode << "\n";
    ASSERT_EQ(resumed.exitCode, 0) << "seed " << seed << ", " << log.str() << "\n" << resumed.out << resumed.err;
    ASSERT_EQ(readFile(out / "gradebook.csv"), referenceGradebook) << "seed " << seed << ", " << log.str();
    ASSERT_EQ(readFile(out / "results.json"), referenceResults) << "seed " << seed << ", " << log.str();
    fs::remove_all(out, ec);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << "fault injection: " << injected << " faults in " << rounds << " rounds (" << seconds << " s):";
  for (const auto& [fault, count] : byKind) std::cout << " " << faultName(fault) << " x" << count << ";";
  std::cout << " every resumed gradebook equal to the undisturbed one\n";
  EXPECT_GE(injected, kFaultsWanted) << "the runs ended before enough faults struck them";
  ::umount2(disk.c_str(), MNT_DETACH);
}

}  // namespace
}  // namespace grader::e2e
