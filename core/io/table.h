#pragma once
// Delimited text tables (CSV, semicolon, tab or whitespace separated) that remember the line each
// row came from, so every later complaint about a cell can say file:line.
#include <string>
#include <vector>

namespace magcal::io {

struct TableRow {
  long line = 0;  ///< 1-based line in the source
  std::vector<std::string> cells;
};

struct Table {
  std::string source;                ///< file name, for messages
  std::vector<std::string> columns;  ///< header names (empty for a headerless table)
  std::vector<TableRow> rows;
  char delimiter = ',';               ///< ' ' means runs of blanks/tabs
  std::vector<std::string> comments;  ///< '#' lines before the header, without the '#'

  /// Index of the column called `name` (exact match), or -1.
  [[nodiscard]] int column(const std::string& name) const;
};

/// Splits one line on `delimiter`; ',' and ';' honour "double quotes" with "" escapes; ' '
/// splits on runs of blanks and tabs.
std::vector<std::string> splitLine(const std::string& line, char delimiter);

/// Guesses the delimiter of a header or data line: ',' then ';' then tab, else whitespace.
char detectDelimiter(const std::string& line);

/// Reads a table. '#' lines and blank lines are skipped. With hasHeader the first other line names
/// the columns; every row must have as many cells as the header (or as the first row), else
/// InputError(source, line, ...).
/// delimiter 0 detects it from the first line.
Table parseTable(const std::string& text, const std::string& source, bool hasHeader,
                 char delimiter = 0);

/// Reads the whole file (InputError if it cannot be opened).
std::string readTextFile(const std::string& path);

/// Parses a number cell strictly: the whole cell, finite. Throws InputError naming the column.
double parseNumber(const std::string& cell, const std::string& source, long line,
                   const std::string& column);

}  // namespace magcal::io
