#pragma once
/// Moodle's own words for its assignment grading worksheet, per language: the column headers its importer
/// matches exactly, the prefix of a participant's Identifier, the decimal separator, and the labels a
/// teacher sees on the upload form. ONE table (moodle_strings.cpp), each string with the Moodle language
/// file it comes from. Nothing here is a translation of ours: a string Moodle does not ship is not here.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace grader::moodle {

enum class Language { English, Catalan, Spanish };

/// "en", "ca", "es".
const char* languageCode(Language language);
std::optional<Language> parseLanguage(std::string_view code);

/// The strings of one language, as Moodle's get_string() returns them with that language pack installed.
struct LanguageStrings {
  Language language;
  /// get_string('recordid', 'assign'): the Identifier column (importer: required, exact match).
  std::string_view identifier;
  /// get_string('hiddenuser', 'assign'): what comes before the participant number in an Identifier. The
  /// importer strips strlen() of it and looks the rest up as the number. English core has a trailing space
  /// ("Participant "); the ca and es packs do not ("Participant", "Participante").
  std::string_view participantPrefix;
  /// get_string('fullname'): the Full name column (not read by the importer).
  std::string_view fullName;
  /// get_string('gradenoun') (Moodle 4.1+; get_string('grade') before, the same text): the Grade column
  /// (importer: required, exact match).
  std::string_view grade;
  /// get_string('maxgrade', 'assign'): the Maximum grade column of a point-graded assignment (not read by
  /// the importer; the grader reads it to scale).
  std::string_view maximumGrade;
  /// get_string('scale', 'assign'): the column a scale-graded assignment has instead.
  std::string_view scale;
  /// get_string('lastmodifiedgrade', 'assign'): the Last modified (grade) column (importer: required,
  /// exact match; its value decides the stale-grade skip).
  std::string_view lastModifiedGrade;
  /// get_string('pluginname', 'assignfeedback_comments') in the newest pack: the Feedback comments column
  /// (importer: optional, exact match; without it no feedback is imported). Earlier packs: feedbackHeaders().
  std::string_view feedbackComments;
  /// get_string('decsep', 'langconfig'): how Moodle writes and reads decimals in this language.
  char decimalSeparator;
  /// get_string('ignoremodified', 'assignfeedback_offline'): the upload form's override box.
  std::string_view overrideBox;
  /// get_string('invalidgradeimport', 'assignfeedback_offline'): what Moodle says when a required column is
  /// missing.
  std::string_view cannotReadWorksheet;
};

/// Every language the table holds, English first.
std::span<const LanguageStrings> allLanguages();
const LanguageStrings& strings(Language language);

/// A Feedback comments header some language pack has used (the strings change between pack versions).
struct FeedbackHeader {
  Language language;
  std::string_view text;
  std::string_view packs;  ///< which packs shipped it, for messages and the README
};
/// Every Feedback comments header known, newest first within a language.
std::span<const FeedbackHeader> feedbackHeaders();

/// The participant number an Identifier cell names ("Participant 12345", "Participant12345",
/// "Participante 12345" -> "12345"): a known prefix of any language (with or without its space), then
/// digits only. nullopt for anything else.
std::optional<std::string> participantNumber(std::string_view identifier);

/// The Identifier the grader writes for participant `number` in `language`'s worksheet: the prefix, ONE
/// space, the number ("Participant 12345", "Participante 12345"). With the space it is matched to the same
/// participant whichever prefix the Moodle site has (with its space, the number follows; without, the
/// number's leading space is ignored by the database's integer comparison).
std::string identifierFor(Language language, std::string_view number);

}  // namespace grader::moodle
