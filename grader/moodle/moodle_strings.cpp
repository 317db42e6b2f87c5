#include "grader/moodle/moodle_strings.h"

#include <array>
#include <cctype>

namespace grader::moodle {
namespace {

// THE table. Sources, read 2026-12 (the language files, not this code, are Moodle's):
//  en: Moodle core, github.com/moodle/moodle: mod/assign/lang/en/assign.php (recordid, hiddenuser with its
//      trailing space, maxgrade, scale, lastmodifiedgrade), lang/en/moodle.php (fullname, gradenoun),
//      mod/assign/feedback/comments/lang/en/assignfeedback_comments.php (pluginname),
//      mod/assign/feedback/offline/lang/en/assignfeedback_offline.php (ignoremodified, invalidgradeimport),
//      lang/en/langconfig.php (decsep). Some core versions define maxgrade twice, the second as
//      "Maximum Grade": the worksheet reader ignores the case of that (unimported) column.
//  ca, es: Moodle's language packs (AMOS, download.moodle.org/langpack/4.5) as mirrored in
//      github.com/projectestac/moodle-langpacks, commit 6340d351 (packs of 2026-06-18): ca/assign.php,
//      ca/moodle.php, ca/assignfeedback_comments.php, ca/assignfeedback_offline.php, ca/langconfig.php, and
//      the same files under es/. The packs' hiddenuser has no trailing space.
constexpr std::array<LanguageStrings, 3> kLanguages{{
    {Language::English, "Identifier", "Participant ", "Full name", "Grade", "Maximum grade", "Scale",
     "Last modified (grade)", "Feedback comments", '.',
     "Allow updating records that have been modified more recently in Moodle than in the spreadsheet.",
     "Moodle could not read the uploaded worksheet. Make sure it is saved in comma separated value format "
     "(.csv) and try again."},
    {Language::Catalan, "Identificador", "Participant", "Nom complet", "Qualificació", "Qualificació màxima",
     "Escala", "Darrera modificació (qualificació)", "Comentaris de retroacció.", ',',
     "Permet l'actualització de registres que s'hagin modificat més recentment a Moodle que al full "
     "de càlcul.",
     "Moodle no ha pogut llegir el full de qualificacions pujat. Assegureu-vos que estigui desat en el "
     "format de valors separats per comes (CSV) i torneu-ho a provar."},
    {Language::Spanish, "Identificador", "Participante", "Nombre completo", "Calificación",
     "Calificación máxima", "Escala", "Última modificación (calificación)",
     "Comentarios de retroalimentación", ',',
     "Permitir la actualización de los registros que se han modificado recientemente en Moodle antes "
     "que en la hoja de cálculo.",
     "Moodle no puede leer la hoja cargada. Asegúrese de que esta guardada utilizando el formato de "
     "separación por comas (.csv) y vuelva a intentarlo."},
}};

// get_string('pluginname', 'assignfeedback_comments') over the packs' history (git log of
// <lang>/assignfeedback_comments.php in projectestac/moodle-langpacks).
constexpr std::array<FeedbackHeader, 5> kFeedbackHeaders{{
    {Language::English, "Feedback comments", "Moodle core, every version"},
    {Language::Catalan, "Comentaris de retroacció.", "ca packs from 2025-11-24"},
    {Language::Catalan, "Comentaris de retroalimentació", "ca packs 2020-07-24 to 2025-10-27"},
    {Language::Catalan, "Comentaris de la retroacció", "ca packs 2015-04-24 to 2019-05-31"},
    {Language::Spanish, "Comentarios de retroalimentación", "es packs 2015-04-24 to 2026-06-18"},
}};

bool allDigits(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text)
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return false;
  return true;
}

std::string_view trimmedRight(std::string_view text) {
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  return text;
}

}  // namespace

const char* languageCode(Language language) {
  switch (language) {
    case Language::English:
      return "en";
    case Language::Catalan:
      return "ca";
    case Language::Spanish:
      return "es";
  }
  return "en";
}

std::optional<Language> parseLanguage(std::string_view code) {
  for (const LanguageStrings& s : kLanguages)
    if (code == languageCode(s.language)) return s.language;
  return std::nullopt;
}

std::span<const LanguageStrings> allLanguages() {
  return kLanguages;
}

const LanguageStrings& strings(Language language) {
  for (const LanguageStrings& s : kLanguages)
    if (s.language == language) return s;
  return kLanguages.front();
}

std::span<const FeedbackHeader> feedbackHeaders() {
  return kFeedbackHeaders;
}

std::optional<std::string> participantNumber(std::string_view identifier) {
  for (const LanguageStrings& s : kLanguages) {
    const std::string_view prefix = trimmedRight(s.participantPrefix);
    if (identifier.substr(0, prefix.size()) != prefix) continue;
    std::string_view rest = identifier.substr(prefix.size());
    if (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    if (allDigits(rest)) return std::string(rest);
  }
  return std::nullopt;
}

std::string identifierFor(Language language, std::string_view number) {
  return std::string(trimmedRight(strings(language).participantPrefix)) + " " + std::string(number);
}

}  // namespace grader::moodle
