#include "importer_model.h"

#include <array>
#include <cctype>
#include <ctime>

namespace grader::moodle_model {
namespace {

/// load_csv_content(): BOM, line ends, trim().
std::string normalised(std::string content) {
  if (content.rfind("\xEF\xBB\xBF", 0) == 0) content.erase(0, 3);
  std::string out;
  for (std::size_t i = 0; i < content.size(); ++i) {
    if (content[i] == '\r') {
      out += '\n';
      if (i + 1 < content.size() && content[i + 1] == '\n') ++i;
    } else {
      out += content[i];
    }
  }
  const auto trimmed = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0' || c == '\x0B';
  };
  std::size_t begin = 0, end = out.size();
  while (begin < end && trimmed(out[begin])) ++begin;
  while (end > begin && trimmed(out[end - 1])) --end;
  return out.substr(begin, end - begin);
}

/// fgetcsv() over the whole content: rows of cells; an empty line (PHP: [null]) is left out.
std::vector<std::vector<std::string>> fgetcsvAll(const std::string& s, char delimiter) {
  std::vector<std::vector<std::string>> rows;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i] == '\n') {  // an empty line
      ++i;
      continue;
    }
    std::vector<std::string> row;
    for (;;) {
      std::string value;
      if (i < s.size() && s[i] == '"') {
        ++i;
        while (i < s.size()) {
          if (s[i] == '\\' && i + 1 < s.size()) {  // PHP's escape: both characters kept, the next not special
            value += s[i];
            value += s[i + 1];
            i += 2;
          } else if (s[i] == '"') {
            if (i + 1 < s.size() && s[i + 1] == '"') {
              value += '"';
              i += 2;
            } else {
              ++i;
              break;
            }
          } else {
            value += s[i++];
          }
        }
      }
      while (i < s.size() && s[i] != delimiter && s[i] != '\n') value += s[i++];
      row.push_back(value);
      if (i < s.size() && s[i] == delimiter) {
        ++i;
        continue;
      }
      break;
    }
    if (i < s.size() && s[i] == '\n') ++i;
    rows.push_back(std::move(row));
  }
  return rows;
}

/// unformat_float(): "" stays empty (nullopt); else PHP's (float) of the text with spaces removed and the
/// decimal separator made '.', which reads the leading number and gives 0 for none.
std::optional<double> unformatFloat(std::string text, char decimalSeparator) {
  const auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0' || c == '\x0B';
  };
  while (!text.empty() && space(text.front())) text.erase(0, 1);
  while (!text.empty() && space(text.back())) text.pop_back();
  if (text.empty()) return std::nullopt;
  std::string cleaned;
  for (const char c : text)
    if (c != ' ') cleaned += c == decimalSeparator ? '.' : c;
  std::size_t used = 0;
  try {
    return std::stod(cleaned, &used);
  } catch (const std::exception&) {
    return 0.0;
  }
}

/// The participant an Identifier names: what follows strlen(prefix) bytes, as a database integer
/// comparison reads it (surrounding spaces ignored, digits only).
std::optional<long> participantOf(const std::string& identifier, const std::string& prefix) {
  if (identifier.size() < prefix.size()) return std::nullopt;
  std::string rest = identifier.substr(prefix.size());
  while (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
  while (!rest.empty() && rest.back() == ' ') rest.pop_back();
  if (rest.empty()) return std::nullopt;
  for (const char c : rest)
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return std::nullopt;
  return std::stol(rest);
}

int monthNumber(std::string word) {
  static constexpr std::array<const char*, 12> kMonths{"january",   "february", "march",    "april",
                                                       "may",       "june",     "july",     "august",
                                                       "september", "october",  "november", "december"};
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (std::size_t m = 0; m < kMonths.size(); ++m)
    if (word == kMonths[m] || (word.size() == 3 && std::string(kMonths[m]).substr(0, 3) == word))
      return static_cast<int>(m) + 1;
  return 0;
}

bool weekday(std::string word) {
  static constexpr std::array<const char*, 7> kDays{"monday", "tuesday",  "wednesday", "thursday",
                                                    "friday", "saturday", "sunday"};
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* d : kDays)
    if (word == d || (word.size() == 3 && std::string(d).substr(0, 3) == word)) return true;
  return false;
}

}  // namespace

std::optional<long> strtotime(const std::string& text, long now) {
  if (text == "now") return now;
  // [Weekday,] D Month YYYY[,] H:MM [AM|PM]: Moodle's English userdate().
  std::vector<std::string> words;
  std::string word;
  for (const char c : text) {
    if (c == ' ' || c == ',') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!word.empty()) words.push_back(word);
  std::size_t at = 0;
  if (at < words.size() && weekday(words[at])) ++at;
  if (words.size() < at + 4) return std::nullopt;
  std::tm tm{};
  try {
    tm.tm_mday = std::stoi(words[at]);
    tm.tm_mon = monthNumber(words[at + 1]) - 1;
    tm.tm_year = std::stoi(words[at + 2]) - 1900;
    const std::string& clock = words[at + 3];
    const std::size_t colon = clock.find(':');
    if (colon == std::string::npos || tm.tm_mon < 0) return std::nullopt;
    tm.tm_hour = std::stoi(clock.substr(0, colon));
    tm.tm_min = std::stoi(clock.substr(colon + 1));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (words.size() > at + 4) {
    const std::string& half = words[at + 4];
    if (half == "PM" || half == "pm")
      tm.tm_hour = tm.tm_hour % 12 + 12;
    else if (half == "AM" || half == "am")
      tm.tm_hour = tm.tm_hour % 12;
    else
      return std::nullopt;
    if (words.size() > at + 5) return std::nullopt;
  }
  return static_cast<long>(::timegm(&tm));
}

Import upload(const Site& site, const std::string& csv, bool overrideBox) {
  Import result;
  const std::vector<std::vector<std::string>> rows = fgetcsvAll(normalised(csv), site.separator);
  if (rows.empty()) {
    result.refused = true;
    result.reason = "csvemptyfile";
    return result;
  }
  for (const std::vector<std::string>& row : rows) {
    if (row.size() != rows.front().size()) {
      result.refused = true;
      result.reason = "csvweirdcolumns";
      return result;
    }
  }
  const std::vector<std::string>& header = rows.front();
  int idIndex = -1, gradeIndex = -1, modifiedIndex = -1, feedbackIndex = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == site.identifierHeader) idIndex = static_cast<int>(i);
    if (header[i] == site.gradeHeader) gradeIndex = static_cast<int>(i);
    if (header[i] == site.lastModifiedHeader) modifiedIndex = static_cast<int>(i);
    if (header[i] == site.feedbackHeader) feedbackIndex = static_cast<int>(i);
  }
  if (idIndex < 0 || gradeIndex < 0 || modifiedIndex < 0) {
    result.refused = true;
    result.reason = "invalidgradeimport";
    return result;
  }
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& row = rows[r];
    const std::optional<long> who =
        participantOf(row[static_cast<std::size_t>(idIndex)], site.participantPrefix);
    if (!who || !site.participants.count(*who)) {
      result.unmatched.push_back(row[static_cast<std::size_t>(idIndex)]);
      continue;
    }
    const Participant& p = site.participants.at(*who);
    const std::optional<double> grade =
        unformatFloat(row[static_cast<std::size_t>(gradeIndex)], site.decimalSeparator);
    const long modified = strtotime(row[static_cast<std::size_t>(modifiedIndex)], site.now).value_or(0);
    const bool hasRecord = p.gradeModified.has_value();
    const bool stale = hasRecord && *p.gradeModified > modified + 60;
    const bool unchanged = hasRecord && (p.grade ? grade && *grade == *p.grade : !grade);
    if (unchanged) {
      result.skipped[*who] = "unchanged";
    } else if (!grade || *grade < 0) {
      result.skipped[*who] = "empty";
    } else if (!overrideBox && stale) {
      result.skipped[*who] = "stale";
    } else if (p.locked) {
      result.skipped[*who] = "locked";
    } else if (*grade > site.maximumGrade) {
      result.skipped[*who] = "above the maximum";
    } else {
      result.grades[*who] = *grade;
    }
    if ((overrideBox || !stale) && feedbackIndex > 0) {
      const std::string& text = row[static_cast<std::size_t>(feedbackIndex)];
      if (text != p.feedback) result.feedback[*who] = text;
    }
  }
  return result;
}

}  // namespace grader::moodle_model
