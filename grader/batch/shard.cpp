#include "grader/batch/shard.h"

#include <charconv>
#include <cstdint>
#include <optional>

#include "grader/intake/submission_hash.h"

namespace grader::batch {
namespace {

std::optional<std::size_t> number(std::string_view text) {
  std::size_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

}  // namespace

Result<Shard> parseShard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const std::string hint = "write --shard K/N with 1 <= K <= N, e.g. --shard 2/4 for the second of four shards";
  if (slash == std::string_view::npos) return fail("--shard " + std::string(text) + " is not K/N", {}, hint);
  const std::optional<std::size_t> k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!k || !n) return fail("--shard " + std::string(text) + " is not K/N", {}, hint);
  if (*n == 0 || *k == 0 || *k > *n)
    return fail("--shard " + std::string(text) + ": K must be between 1 and N", {}, hint);
  return Shard{*k, *n};
}

bool inShard(const Shard& shard, std::string_view studentId) {
  if (shard.count <= 1) return true;
  // The first 16 hex digits of the id's XXH3-128: stable across machines and runs.
  const std::string hash = intake::hashBytes(studentId);
  std::uint64_t value = 0;
  std::from_chars(hash.data(), hash.data() + 16, value, 16);
  return value % shard.count == shard.index - 1;
}

}  // namespace grader::batch
