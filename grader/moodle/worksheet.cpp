#include "grader/moodle/worksheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>

namespace grader::moodle {
namespace {

constexpr std::array<char, 4> kDelimiters{',', ';', '\t', ':'};

const char* delimiterName(char delimiter) {
  switch (delimiter) {
    case ';':
      return "semicolon";
    case '\t':
      return "tab";
    case ':':
      return "colon";
    default:
      return "comma";
  }
}

/// True when `bytes` is well-formed UTF-8 (no overlong forms, no surrogates).
bool isUtf8(std::string_view bytes) {
  for (std::size_t i = 0; i < bytes.size();) {
    const auto lead = static_cast<unsigned char>(bytes[i]);
    const std::size_t length = lead < 0x80                    ? 1
                               : lead >= 0xC2 && lead <= 0xDF ? 2
                               : lead >= 0xE0 && lead <= 0xEF ? 3
                               : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                              : 0;
    if (length == 0 || i + length > bytes.size()) return false;
    char32_t code = length == 1   ? lead
                    : length == 2 ? lead & 0x1Fu
                    : length == 3 ? lead & 0x0Fu
                                  : lead & 0x07u;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(bytes[i + k]);
      if ((next & 0xC0u) != 0x80u) return false;
      code = (code << 6) | (next & 0x3Fu);
    }
    const char32_t smallest = length == 1 ? 0 : length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += length;
  }
  return true;
}

/// Lower-case ASCII, without '.' and surrounding spaces: how two spellings of a header are compared when the
/// exact text does not match (a pack's trailing period, a capital).
std::string loose(std::string_view text) {
  std::string out;
  for (const char c : text)
    if (c != '.') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::size_t first = out.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  return out.substr(first, out.find_last_not_of(' ') - first + 1);
}

std::optional<std::size_t> findColumn(const CsvRow& header, std::string_view text) {
  for (std::size_t i = 0; i < header.cells.size(); ++i)
    if (header.cells[i].text == text) return i;
  return std::nullopt;
}

std::optional<std::size_t> findColumnLoosely(const CsvRow& header, std::string_view text) {
  const std::string wanted = loose(text);
  for (std::size_t i = 0; i < header.cells.size(); ++i)
    if (loose(header.cells[i].text) == wanted) return i;
  return std::nullopt;
}

/// The three columns Moodle requires, found in one language.
struct RequiredColumns {
  Language language;
  std::size_t identifier, grade, lastModified;
};

std::optional<RequiredColumns> requiredColumns(const CsvRow& header) {
  for (const LanguageStrings& s : allLanguages()) {
    const auto id = findColumn(header, s.identifier);
    const auto grade = findColumn(header, s.grade);
    const auto modified = findColumn(header, s.lastModifiedGrade);
    if (id && grade && modified) return RequiredColumns{s.language, *id, *grade, *modified};
  }
  return std::nullopt;
}

/// Why a header is not a worksheet's: what it has of the three columns, in the language it has most of.
std::string missingColumns(const CsvRow& header) {
  const LanguageStrings* best = &allLanguages().front();
  int bestCount = -1;
  for (const LanguageStrings& s : allLanguages()) {
    const int count = (findColumn(header, s.identifier) ? 1 : 0) + (findColumn(header, s.grade) ? 1 : 0) +
                      (findColumn(header, s.lastModifiedGrade) ? 1 : 0);
    if (count > bestCount) {
      best = &s;
      bestCount = count;
    }
  }
  if (bestCount <= 0) {
    std::string found;
    for (std::size_t i = 0; i < header.cells.size() && i < 6; ++i)
      found += (found.empty() ? "" : ", ") + ("\"" + header.cells[i].text + "\"");
    if (header.cells.size() > 6) found += ", ...";
    return "its first row has no Identifier, Grade and Last modified (grade) columns in English, Catalan or "
           "Spanish (it has " +
           found + ")";
  }
  std::string missing;
  for (const std::string_view column : {best->identifier, best->grade, best->lastModifiedGrade})
    if (!findColumn(header, column))
      missing += (missing.empty() ? "\"" : ", \"") + std::string(column) + "\"";
  return fmt::format(
      "its first row has no {} column (in {}), and Moodle refuses a worksheet without it (\"{}\")", missing,
      languageCode(best->language), best->cannotReadWorksheet);
}

/// A decimal number as a worksheet writes it: digits, at most one '.' or ',' (the separator).
struct ParsedDecimal {
  double value = 0.0;
  int decimals = 0;
  std::optional<char> separator;
};
std::optional<ParsedDecimal> parseDecimal(std::string_view text) {
  ParsedDecimal parsed;
  std::string normal;
  bool digits = false;
  for (const char c : text) {
    if (std::isdigit(static_cast<unsigned char>(c)) != 0) {
      normal += c;
      digits = true;
      if (parsed.separator) ++parsed.decimals;
    } else if ((c == '.' || c == ',') && !parsed.separator) {
      parsed.separator = c;
      normal += '.';
    } else {
      return std::nullopt;
    }
  }
  if (!digits) return std::nullopt;
  parsed.value = std::stod(normal);
  return parsed;
}

/// True when PHP's strtotime() can read `date` as Moodle's userdate() writes it ("Thursday, 12 December
/// 2026, 4:08 PM"): every word is an English month or weekday name (full or three letters) or AM/PM, and
/// one is a month. strtotime() knows no other language: "dijous, 12 desembre 2026, 16:08" is false to it.
bool englishDate(std::string_view date) {
  static constexpr std::array<std::string_view, 40> kWords{
      "january",   "february", "march",     "april",    "may",    "june",     "july",   "august",
      "september", "october",  "november",  "december", "jan",    "feb",      "mar",    "apr",
      "jun",       "jul",      "aug",       "sep",      "sept",   "oct",      "nov",    "dec",
      "monday",    "tuesday",  "wednesday", "thursday", "friday", "saturday", "sunday", "mon",
      "tue",       "wed",      "thu",       "fri",      "sat",    "sun",      "am",     "pm"};
  bool month = false;
  std::string word;
  const auto endWord = [&]() {
    if (word.empty()) return true;
    const auto at = std::find(kWords.begin(), kWords.end(), word);
    if (at == kWords.end()) return false;
    month = month || at - kWords.begin() < 24;
    word.clear();
    return true;
  };
  for (const char c : date) {
    if (std::isalpha(static_cast<unsigned char>(c)) != 0 || static_cast<unsigned char>(c) >= 0x80) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!endWord()) {
      return false;
    }
  }
  return endWord() && month;
}

Failure refusal(const std::string& name, const std::string& why, const std::string& hint) {
  return fail(name + ": not a grading worksheet Moodle would take: " + why, {name, 0, 0}, hint);
}

constexpr const char* kDownloadHint =
    "download it from the assignment (View all submissions -> Grading action -> Download grading "
    "worksheet) and give that file as it is";

}  // namespace

std::string formatDecimal(double value, int decimals, char separator) {
  std::string text = fmt::format("{:.{}f}", value, std::max(0, decimals));
  std::replace(text.begin(), text.end(), '.', separator);
  return text;
}

double scaleGrade(double points, double maxPoints, double maximum, int decimals) {
  if (maxPoints <= 0.0) return 0.0;
  const double factor = std::pow(10.0, std::max(0, decimals));
  const double scaled = std::floor(points / maxPoints * maximum * factor + 0.5 + 1e-9) / factor;
  return std::clamp(scaled, 0.0, maximum);
}

Result<Worksheet> readWorksheet(std::string name, std::string bytes) {
  if (!isUtf8(bytes))
    return refusal(name, "it is not UTF-8 text (a spreadsheet may have saved it in another encoding)",
                   "save it as \"CSV UTF-8\", or " + std::string(kDownloadHint));
  Worksheet sheet;
  sheet.name = std::move(name);
  sheet.bytes = std::move(bytes);
  std::optional<RequiredColumns> required;
  for (const char delimiter : kDelimiters) {
    CsvTable table = parseCsv(sheet.bytes, delimiter);
    if (table.rows.empty()) continue;
    if ((required = requiredColumns(table.rows.front()))) {
      sheet.table = std::move(table);
      break;
    }
  }
  if (!required) {
    const CsvTable comma = parseCsv(sheet.bytes, ',');
    if (comma.rows.empty()) return refusal(sheet.name, "it is empty", kDownloadHint);
    return refusal(sheet.name, missingColumns(comma.rows.front()), kDownloadHint);
  }
  const LanguageStrings& words = strings(required->language);
  sheet.language = required->language;
  sheet.columns.identifier = required->identifier;
  sheet.columns.grade = required->grade;
  sheet.columns.lastModified = required->lastModified;
  const CsvRow& header = sheet.table.rows.front();
  const char delimiter = sheet.table.delimiter;

  const std::optional<std::size_t> maximum = findColumnLoosely(header, words.maximumGrade);
  if (!maximum) {
    if (findColumn(header, words.scale))
      return refusal(
          sheet.name,
          "the assignment is graded with a scale (its worksheet has a \"" + std::string(words.scale) +
              "\" column), and the grader gives points",
          "set the assignment's grade type to Point (Edit settings -> Grade), download the worksheet "
          "again, and grade once more");
    return refusal(sheet.name,
                   "it has no \"" + std::string(words.maximumGrade) +
                       "\" column, so the grader cannot scale its points to the assignment's maximum",
                   kDownloadHint);
  }
  sheet.columns.maximumGrade = *maximum;

  // Feedback comments: the exact header of a known pack, else one that differs only in case or a period.
  for (const FeedbackHeader& known : feedbackHeaders()) {
    if (const auto column = findColumn(header, known.text)) {
      sheet.columns.feedback = column;
      break;
    }
  }
  if (!sheet.columns.feedback) {
    for (const FeedbackHeader& known : feedbackHeaders()) {
      if (const auto column = findColumnLoosely(header, known.text)) {
        sheet.columns.feedback = column;
        sheet.notes.push_back({Severity::Note,
                               {sheet.name, 1, 0},
                               "the Feedback comments column is \"" + header.cells[*column].text +
                                   "\", which no language pack the grader knows writes exactly (\"" +
                                   std::string(known.text) + "\", " + std::string(known.packs) +
                                   "): it is filled all the same, as Moodle wrote its header",
                               ""});
        break;
      }
    }
  }
  if (sheet.columns.feedback) {
    sheet.feedbackHeader = header.cells[*sheet.columns.feedback].text;
  } else {
    sheet.notes.push_back(
        {Severity::Warning,
         {sheet.name, 1, 0},
         "the worksheet has no Feedback comments column: only grades are filled, and the students "
         "get no feedback through it",
         "turn on \"Feedback comments\" in the assignment's settings (Feedback types) and download "
         "the worksheet again"});
  }
  if (delimiter != ',')
    sheet.notes.push_back({Severity::Note,
                           {sheet.name, 0, 0},
                           std::string("the worksheet is ") + delimiterName(delimiter) +
                               "-separated (not as Moodle writes it): choose \"" + delimiterName(delimiter) +
                               "\" as the separator when you upload it",
                           ""});

  std::optional<ParsedDecimal> maximumValue;
  std::size_t unreadableDates = 0;
  std::string unreadableExample;
  for (std::size_t r = 1; r < sheet.table.rows.size(); ++r) {
    const CsvRow& row = sheet.table.rows[r];
    if (row.blank()) continue;
    if (row.cells.size() != header.cells.size())
      return refusal(
          sheet.name,
          fmt::format("line {} has {} cells and the header {}, and Moodle refuses such a worksheet", row.line,
                      row.cells.size(), header.cells.size()),
          kDownloadHint);
    WorksheetRow entry;
    entry.row = r;
    entry.identifier = row.cells[sheet.columns.identifier].text;
    entry.participant = participantNumber(entry.identifier);
    sheet.rows.push_back(std::move(entry));

    const std::string& maxText = row.cells[sheet.columns.maximumGrade].text;
    if (!maximumValue && !maxText.empty()) {
      maximumValue = parseDecimal(maxText);
      if (!maximumValue || maximumValue->value <= 0.0)
        return refusal(
            sheet.name,
            fmt::format("line {}: the maximum grade \"{}\" is not a positive number", row.line, maxText),
            kDownloadHint);
    }
    const std::string& date = row.cells[sheet.columns.lastModified].text;
    if (!date.empty() && date != "-" && !englishDate(date)) {
      ++unreadableDates;
      if (unreadableExample.empty()) unreadableExample = date;
    }
  }
  if (maximumValue) {
    sheet.maximumGrade = maximumValue->value;
    sheet.decimals = maximumValue->decimals;
    sheet.decimalSeparator = maximumValue->separator.value_or(words.decimalSeparator);
  } else {
    sheet.decimalSeparator = words.decimalSeparator;
  }
  if (unreadableDates > 0)
    sheet.notes.push_back(
        {Severity::Warning,
         {sheet.name, 0, 0},
         fmt::format(
             "{} participant{} already {} a grade in Moodle whose \"{}\" date (\"{}\") is not in English: "
             "Moodle reads that date with PHP's strtotime(), which knows only English, and skips "
             "{} unless the override box is ticked",
             unreadableDates, unreadableDates == 1 ? "" : "s", unreadableDates == 1 ? "has" : "have",
             words.lastModifiedGrade, unreadableExample,
             unreadableDates == 1 ? "that student" : "those students"),
         "when you upload, tick \"" + std::string(words.overrideBox) + "\""});
  return sheet;
}

FilledWorksheet fillWorksheet(const Worksheet& sheet, const std::vector<WorksheetEntry>& entries) {
  FilledWorksheet filled;
  std::map<std::string, std::vector<const WorksheetEntry*>> byParticipant;
  for (const WorksheetEntry& e : entries) {
    if (e.participant.empty()) {
      filled.submissionsWithoutRow.push_back(e.student);
      continue;
    }
    byParticipant[e.participant].push_back(&e);
  }
  std::map<std::string, bool> hasRow;
  struct Replacement {
    std::size_t begin, end;
    std::string text;
  };
  std::vector<Replacement> replacements;
  const char delimiter = sheet.table.delimiter;
  for (const WorksheetRow& row : sheet.rows) {
    const auto found = row.participant ? byParticipant.find(*row.participant) : byParticipant.end();
    if (found == byParticipant.end()) {
      filled.rowsWithoutSubmission.push_back(row.identifier);
      continue;
    }
    hasRow[found->first] = true;
    if (found->second.size() > 1) {
      if (std::find(filled.ambiguousParticipants.begin(), filled.ambiguousParticipants.end(), found->first) ==
          filled.ambiguousParticipants.end())
        filled.ambiguousParticipants.push_back(found->first);
      continue;
    }
    const WorksheetEntry& entry = *found->second.front();
    const CsvRow& cells = sheet.table.rows[row.row];
    const CsvCell& grade = cells.cells[sheet.columns.grade];
    const std::string gradeText =
        entry.points
            ? formatDecimal(scaleGrade(*entry.points, entry.maxPoints, sheet.maximumGrade, sheet.decimals),
                            sheet.decimals, sheet.decimalSeparator)
            : std::string();
    replacements.push_back({grade.begin, grade.end, csvCell(gradeText, delimiter)});
    if (sheet.columns.feedback) {
      const CsvCell& feedback = cells.cells[*sheet.columns.feedback];
      replacements.push_back(
          {feedback.begin, feedback.end, csvCell(spreadsheetSafe(entry.feedback), delimiter)});
    }
    ++filled.filledRows;
  }
  for (const auto& [participant, claimants] : byParticipant)
    if (!hasRow.count(participant))
      for (const WorksheetEntry* e : claimants) filled.submissionsWithoutRow.push_back(e->student);

  std::sort(replacements.begin(), replacements.end(),
            [](const Replacement& a, const Replacement& b) { return a.begin < b.begin; });
  std::size_t at = 0;
  for (const Replacement& r : replacements) {
    filled.bytes.append(sheet.bytes, at, r.begin - at);
    filled.bytes += r.text;
    at = r.end;
  }
  filled.bytes.append(sheet.bytes, at, std::string::npos);
  return filled;
}

}  // namespace grader::moodle
