#include "grader/app/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace grader::app {
namespace {

std::string duration(double seconds) {
  const auto s = static_cast<long>(std::lround(std::max(0.0, seconds)));
  return s >= 60 ? fmt::format("{}m{:02}s", s / 60, s % 60) : fmt::format("{}s", s);
}

}  // namespace

void ProgressPrinter::update(const batch::ClassProgress& p) {
  const std::size_t gradedNow = p.done - p.resumed;
  const double rate = p.elapsedSeconds > 0.0 ? static_cast<double>(gradedNow) / p.elapsedSeconds : 0.0;
  const std::size_t left = p.total - p.done;
  if (!terminal_) {
    if (p.last == nullptr) {
      if (p.resumed > 0) out_ << fmt::format("resumed {} of {} submissions from the journal\n", p.resumed, p.total);
      return;
    }
    const batch::ClassProgress& q = p;
    out_ << fmt::format("[{:>{}}/{}] {}: {} {}/{}{}\n", q.done, std::to_string(q.total).size(), q.total,
                        q.last->student.id, q.last->verdict,
                        q.last->points ? fmt::format("{:g}", *q.last->points) : std::string("-"),
                        fmt::format("{:g}", q.last->maxPoints),
                        q.last->diagnosis.empty() ? std::string() : " (" + q.last->diagnosis + ")");
    out_.flush();
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && p.done != p.total && now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  drawn_ = true;
  constexpr std::size_t kWidth = 30;
  const std::size_t filled = p.total == 0 ? kWidth : kWidth * p.done / p.total;
  std::string line = fmt::format("\r\033[K{}/{} [{}{}] {:.1f}/s", p.done, p.total, std::string(filled, '#'),
                                 std::string(kWidth - filled, '-'), rate);
  if (rate > 0.0 && left > 0) line += " ETA " + duration(static_cast<double>(left) / rate);
  if (p.resumed > 0) line += fmt::format(", {} resumed", p.resumed);
  if (p.notGraded > 0) line += fmt::format(", {} not graded", p.notGraded);
  out_ << line;
  out_.flush();
}

void ProgressPrinter::finish() {
  if (terminal_ && drawn_) out_ << "\n";
  out_.flush();
}

}  // namespace grader::app
