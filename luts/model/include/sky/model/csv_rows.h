#pragma once
// The rows of a small comma-separated text (the colour table, the matrix file, query lists):
// blank lines and lines starting with '#' skipped, a trailing '\r' dropped, cells split at ','
// (no quoting: none of these files needs it). Each row keeps its 1-based line number, so a
// reader's error can name the line.
#include <string>
#include <vector>

namespace sky::model {

struct CsvRow {
  int line_no = 0;
  std::vector<std::string> cells;
};

std::vector<CsvRow> csvRows(const std::string& text);

}  // namespace sky::model
