#pragma once
/// The fault catalogue for people: each fault's title, the misconception behind it and the fix, in the
/// languages of the course (English, Catalan, Spanish), and the source pattern to look for. The texts live
/// in catalogue.toml, built into the binary; a test holds that every fault has every text.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "grader/core/result.h"
#include "grader/model/faults.h"

namespace grader::diagnose {

enum class Language { English, Catalan, Spanish };
inline constexpr std::size_t kLanguageCount = 3;
/// "en", "ca", "es".
const char* languageCode(Language language);
std::optional<Language> parseLanguage(std::string_view code);

/// The few words around catalogue texts in reports, in each language.
struct ReportWords {
  const char* fix;       ///< "fix"
  const char* lookFor;   ///< "look for"
  const char* observed;  ///< "seen in real submissions"
};
const ReportWords& reportWords(Language language);

struct FaultText {
  std::string title;        ///< one line: "NormalMatrix without the inverse transpose"
  std::string explanation;  ///< the misconception, and what it does to the picture
  std::string fix;          ///< what to write instead
};

struct FaultEntry {
  model::FaultId id = model::FaultId::NormalNotTransformed;
  bool observed = false;  ///< seen in real students' submissions
  std::string pattern;    ///< what it looks like in the source
  std::array<FaultText, kLanguageCount> texts;

  const FaultText& text(Language language) const { return texts[static_cast<std::size_t>(language)]; }
};

class Catalogue {
 public:
  /// The built-in catalogue. Fails only if the embedded file is broken (a build problem, caught by tests).
  static Result<Catalogue> builtIn();

  const FaultEntry& entry(model::FaultId fault) const { return entries_[static_cast<std::size_t>(fault)]; }
  const std::vector<FaultEntry>& entries() const { return entries_; }

 private:
  std::vector<FaultEntry> entries_;  ///< in FaultId order
};

}  // namespace grader::diagnose
