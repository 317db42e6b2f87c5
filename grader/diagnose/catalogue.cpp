#include "grader/diagnose/catalogue.h"

#include <toml++/toml.h>

#include "grader/diagnose/catalogue_file.h"

namespace grader::diagnose {
namespace {

constexpr std::array<Language, kLanguageCount> kLanguages{Language::English, Language::Catalan, Language::Spanish};

}  // namespace

const char* languageCode(Language language) {
  switch (language) {
    case Language::English: return "en";
    case Language::Catalan: return "ca";
    case Language::Spanish: return "es";
  }
  return "en";
}

std::optional<Language> parseLanguage(std::string_view code) {
  for (Language l : kLanguages)
    if (code == languageCode(l)) return l;
  return std::nullopt;
}

const ReportWords& reportWords(Language language) {
  static constexpr std::array<ReportWords, kLanguageCount> kWords{{
      {"fix", "look for", "seen in real submissions"},
      {"com arreglar-ho", "què cal buscar", "vist en entregues reals"},
      {"cómo arreglarlo", "qué buscar", "visto en entregas reales"},
  }};
  return kWords[static_cast<std::size_t>(language)];
}

Result<Catalogue> Catalogue::builtIn() {
  const std::string origin = "built-in:catalogue.toml";
  toml::table root;
  try {
    root = toml::parse(embeddedCatalogue().front().text, origin);
  } catch (const toml::parse_error& e) {
    return fail(std::string(e.description()), {origin, static_cast<int>(e.source().begin.line), 0});
  }
  Catalogue catalogue;
  for (model::FaultId fault : model::allFaults()) {
    const std::string key(model::faultKey(fault));
    const toml::table* t = root[key].as_table();
    if (t == nullptr) return fail("the fault catalogue has no entry for " + key, {origin, 0, 0});
    FaultEntry entry;
    entry.id = fault;
    entry.observed = (*t)["observed"].value_or(false);
    entry.pattern = (*t)["pattern"].value_or(std::string());
    for (Language language : kLanguages) {
      const toml::node_view<const toml::node> texts = (*t)[languageCode(language)];
      FaultText& text = entry.texts[static_cast<std::size_t>(language)];
      text.title = texts["title"].value_or(std::string());
      text.explanation = texts["explanation"].value_or(std::string());
      text.fix = texts["fix"].value_or(std::string());
      if (text.title.empty() || text.explanation.empty() || text.fix.empty())
        return fail("the fault catalogue lacks the " + std::string(languageCode(language)) + " text of " + key,
                    {origin, 0, 0});
    }
    catalogue.entries_.push_back(std::move(entry));
  }
  return catalogue;
}

}  // namespace grader::diagnose
