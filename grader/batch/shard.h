#pragma once
/// Sharding a class across machines: `--shard K/N` grades a deterministic share of the students, chosen by a
/// hash of each student's id, so a student's shard does not depend on who else handed in. Any job engine
/// (a CI matrix, Kubernetes indexed jobs, a Slurm array) runs the N shards; `grader merge` joins them.

#include <cstddef>
#include <string>
#include <string_view>

#include "grader/core/result.h"

namespace grader::batch {

struct Shard {
  std::size_t index = 1;  ///< 1-based: K of K/N
  std::size_t count = 1;  ///< N
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "2/4" -> {2, 4}. Fails with the reason for anything else (0/4, 5/4, 2-4, 2/0).
Result<Shard> parseShard(std::string_view text);

/// True when the student `studentId` belongs to `shard`.
bool inShard(const Shard& shard, std::string_view studentId);

}  // namespace grader::batch
