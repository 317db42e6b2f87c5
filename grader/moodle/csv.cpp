#include "grader/moodle/csv.h"

namespace grader::moodle {

CsvTable parseCsv(std::string_view bytes, char delimiter) {
  CsvTable table;
  table.delimiter = delimiter;
  std::size_t i = 0;
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") {
    table.byteOrderMark = true;
    i = 3;
  }
  std::size_t line = 1;
  const auto atLineEnd = [&](std::size_t at) {
    return at < bytes.size() && (bytes[at] == '\n' || bytes[at] == '\r');
  };
  // Consumes one line end at `at` (\r\n counts once) and returns the position after it.
  const auto skipLineEnd = [&](std::size_t at) {
    if (bytes[at] == '\r' && at + 1 < bytes.size() && bytes[at + 1] == '\n') return at + 2;
    return at + 1;
  };
  while (i < bytes.size()) {
    CsvRow row;
    row.line = line;
    for (;;) {
      CsvCell cell;
      cell.begin = i;
      if (i < bytes.size() && bytes[i] == '"') {
        ++i;
        for (;;) {
          if (i >= bytes.size()) break;  // unterminated: the cell runs to the end
          const char c = bytes[i];
          if (c == '"') {
            if (i + 1 < bytes.size() && bytes[i + 1] == '"') {
              cell.text += '"';
              i += 2;
              continue;
            }
            ++i;  // the closing quote
            break;
          }
          if (c == '\n' || c == '\r') ++line;
          if (c == '\r' && i + 1 < bytes.size() && bytes[i + 1] == '\n') {
            cell.text += "\r\n";
            i += 2;
            continue;
          }
          cell.text += c;
          ++i;
        }
      }
      // Unquoted text (or what follows a closing quote) up to the delimiter or the line end.
      while (i < bytes.size() && bytes[i] != delimiter && !atLineEnd(i)) cell.text += bytes[i++];
      cell.end = i;
      row.cells.push_back(std::move(cell));
      if (i < bytes.size() && bytes[i] == delimiter) {
        ++i;
        continue;
      }
      break;
    }
    table.rows.push_back(std::move(row));
    if (atLineEnd(i)) {
      i = skipLineEnd(i);
      ++line;
    }
  }
  return table;
}

std::string csvCell(std::string_view text, char delimiter) {
  bool enclose = false;
  for (const char c : text)
    if (c == delimiter || c == '"' || c == '\n' || c == '\r' || c == '\t' || c == ' ') enclose = true;
  if (!enclose) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string spreadsheetSafe(std::string_view text) {
  if (!text.empty()) {
    const char first = text.front();
    if (first == '=' || first == '+' || first == '-' || first == '@' || first == '\t' || first == '\r')
      return "'" + std::string(text);
  }
  return std::string(text);
}

}  // namespace grader::moodle
