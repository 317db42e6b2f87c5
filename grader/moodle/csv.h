#pragma once
/// CSV as Moodle writes and reads its grading worksheets. Moodle writes with PHP's fputcsv (through its
/// dataformat_csv writer: a UTF-8 byte order mark, then one fputcsv line per row, "\n" line ends) and reads
/// with fgetcsv after dropping the byte order mark and turning "\r\n" and "\r" into "\n"
/// (lib/csvlib.class.php, csv_import_reader::load_csv_content). Cells are kept with their byte ranges, so a
/// worksheet can be rewritten with a few cells changed and every other byte as it was.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace grader::moodle {

/// One cell: its text (quotes removed, "" as "), and where its bytes are in the file.
struct CsvCell {
  std::string text;
  std::size_t begin = 0;  ///< first byte of the cell (its opening quote when quoted)
  std::size_t end = 0;    ///< one past its last byte (its closing quote when quoted)
};

/// One row: its cells and where it starts (its line, 1-based, for messages).
struct CsvRow {
  std::vector<CsvCell> cells;
  std::size_t line = 0;
  bool blank() const { return cells.size() == 1 && cells.front().text.empty(); }
};

struct CsvTable {
  bool byteOrderMark = false;  ///< the file starts with EF BB BF (kept, not part of the first cell)
  char delimiter = ',';
  std::vector<CsvRow> rows;
};

/// Splits `bytes` into rows and cells with `delimiter`. Line ends (\n, \r\n, \r) outside quotes end a row;
/// inside quotes they are part of the cell. A quote doubled inside a quoted cell is one quote. Lenient as
/// PHP's fgetcsv: text after a closing quote, up to the delimiter, still belongs to the cell. A row that is
/// empty gives one empty cell (blank()).
CsvTable parseCsv(std::string_view bytes, char delimiter);

/// One cell as PHP's fputcsv writes it with `delimiter`, '"' and no escape character (Moodle's OpenSpout
/// writer): enclosed in quotes when it holds the delimiter, a quote, a line break, a tab or a space, quotes
/// doubled.
std::string csvCell(std::string_view text, char delimiter = ',');

/// A cell's text made safe for a spreadsheet that would take it for a formula (CSV injection): a text
/// starting with = + - @ TAB or CR gets a leading '. Numbers are never passed through this.
std::string spreadsheetSafe(std::string_view text);

}  // namespace grader::moodle
