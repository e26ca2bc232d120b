#include "sky/model/csv_rows.h"

#include <sstream>

namespace sky::model {

std::vector<CsvRow> csvRows(const std::string& text) {
  std::vector<CsvRow> rows;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    CsvRow row{line_no, {}};
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.cells.push_back(cell);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace sky::model
