#include "grader/diagnose/catalogue.h"

#include <toml++/toml.h>

#include <optional>
#include <utility>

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

namespace {

Result<toml::table> parseEmbedded(std::string_view id, const std::string& origin) {
  for (const EmbeddedFile& file : embeddedCatalogue()) {
    if (file.id != id) continue;
    try {
      return toml::parse(file.text, origin);
    } catch (const toml::parse_error& e) {
      return fail(std::string(e.description()), {origin, static_cast<int>(e.source().begin.line), 0});
    }
  }
  return fail("the grader was built without " + origin, {origin, 0, 0});
}

/// A hand-written entry of catalogue.toml.
Result<FaultEntry> handWritten(model::FaultId fault, const toml::table& root, const std::string& origin) {
  const std::string key(model::faultKey(fault));
  const toml::table* t = root[key].as_table();
  if (t == nullptr) return fail("the fault catalogue has no entry for " + key, {origin, 0, 0});
  FaultEntry entry;
  entry.id = fault;
  entry.pattern = (*t)["pattern"].value_or(std::string());
  for (Language language : kLanguages) {
    const toml::node_view<const toml::node> texts = (*t)[languageCode(language)];
    FaultText& text = entry.texts[static_cast<std::size_t>(language)];
    text.title = texts["title"].value_or(std::string());
    text.explanation = texts["explanation"].value_or(std::string());
    text.fix = texts["fix"].value_or(std::string());
  }
  return entry;
}

/// `text` with every {name} replaced: words.<language>.<value> for `term` and `what`, else the parameter
/// `name_<language>` or `name`. nullopt (and `missing` set) when a placeholder has no value.
std::optional<std::string> fill(std::string_view text, const toml::table& params, const toml::table& root,
                                Language language, std::string& missing) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('{', i);
    if (open == std::string_view::npos) break;
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) break;
    out.append(text.substr(i, open - i));
    const std::string name(text.substr(open + 1, close - open - 1));
    const std::string code = languageCode(language);
    std::optional<std::string> value = params[name + "_" + code].value<std::string>();
    if (!value) value = params[name].value<std::string>();
    if (value && (name == "term" || name == "what")) value = root["words"][code][*value].value<std::string>();
    if (!value) {
      missing = name;
      return std::nullopt;
    }
    out += *value;
    i = close + 1;
  }
  out.append(text.substr(i));
  return out;
}

/// A generated entry: the operator's templates of generated.toml with the fault's parameters.
Result<FaultEntry> generated(model::FaultId fault, const toml::table& root, const std::string& origin) {
  const std::string key(model::faultKey(fault));
  const toml::table* params = root["fault"][key].as_table();
  if (params == nullptr) return fail("the error model has no entry for the generated fault " + key, {origin, 0, 0});
  const std::string op = (*params)["operator"].value_or(std::string());
  const toml::table* templates = root["operator"][op].as_table();
  if (templates == nullptr) return fail("the generated fault " + key + " names no known operator ('" + op + "')", {origin, 0, 0});
  FaultEntry entry;
  entry.id = fault;
  std::string missing;
  std::optional<std::string> pattern =
      fill((*templates)["pattern"].value_or(std::string_view()), *params, root, Language::English, missing);
  if (!pattern) return fail("the generated fault " + key + " gives no value for {" + missing + "} in its pattern", {origin, 0, 0});
  entry.pattern = std::move(*pattern);
  for (Language language : kLanguages) {
    const toml::node_view<const toml::node> texts = (*templates)[languageCode(language)];
    FaultText& text = entry.texts[static_cast<std::size_t>(language)];
    for (auto [field, name] : {std::pair{&text.title, "title"}, std::pair{&text.explanation, "explanation"},
                               std::pair{&text.fix, "fix"}}) {
      std::optional<std::string> value = fill(texts[name].value_or(std::string_view()), *params, root, language, missing);
      if (!value)
        return fail("the generated fault " + key + " gives no value for {" + missing + "} in the " +
                        languageCode(language) + " " + name + " of operator " + op,
                    {origin, 0, 0});
      *field = std::move(*value);
    }
    // A title whose template starts with a word of [words] ("{what}: ..." gives "the normal: ...") starts a
    // sentence; one that starts with code ("pow() ...", "gl_Position") stays as written.
    const std::string_view titleTemplate = texts["title"].value_or(std::string_view());
    const bool startsWithWord = titleTemplate.starts_with("{what}") || titleTemplate.starts_with("{term}");
    if (startsWithWord && !text.title.starts_with("gl_") && !text.title.empty() && text.title[0] >= 'a' &&
        text.title[0] <= 'z')
      text.title[0] = static_cast<char>(text.title[0] - 'a' + 'A');
  }
  return entry;
}

}  // namespace

Result<Catalogue> Catalogue::builtIn() {
  const Result<toml::table> written = parseEmbedded("catalogue", "built-in:catalogue.toml");
  if (!written) return written.failure();
  const Result<toml::table> operators = parseEmbedded("generated", "built-in:generated.toml");
  if (!operators) return operators.failure();
  Catalogue catalogue;
  for (model::FaultId fault : model::allFaults()) {
    const model::FaultInfo info = model::faultInfo(fault);
    Result<FaultEntry> entry = info.generated ? generated(fault, *operators, "built-in:generated.toml")
                                              : handWritten(fault, *written, "built-in:catalogue.toml");
    if (!entry) return entry.failure();
    entry->observed = info.observed;
    for (Language language : kLanguages) {
      const FaultText& text = entry->text(language);
      if (text.title.empty() || text.explanation.empty() || text.fix.empty())
        return fail("the fault catalogue lacks the " + std::string(languageCode(language)) + " text of " +
                        std::string(model::faultKey(fault)),
                    {info.generated ? "built-in:generated.toml" : "built-in:catalogue.toml", 0, 0});
    }
    catalogue.entries_.push_back(std::move(*entry));
  }
  return catalogue;
}

}  // namespace grader::diagnose
