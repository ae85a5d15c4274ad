// Reads the small reference tables next to the physics tests: '#' lines are comments (source,
// units), the first other line names the columns, the rest are rows of numbers.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace erodem::physics::test {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error("reference table has no column '" + name + "'");
  }
  double at(std::size_t row, const std::string& name) const {
    return rows.at(row).at(column(name));
  }
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}

// Loads ERODEM_PHYSICS_TEST_DATA/<name>; throws with the path if it is missing or malformed.
inline CsvTable load_reference_table(const std::string& name) {
  const std::string path = std::string(ERODEM_PHYSICS_TEST_DATA) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference table " + path);
  CsvTable t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv_line(line);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw std::runtime_error(path + ": row with " + std::to_string(cells.size()) +
                               " cells, header has " + std::to_string(t.columns.size()));
    std::vector<double> row;
    for (const auto& c : cells)
      row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  if (t.rows.empty()) throw std::runtime_error(path + ": no data rows");
  return t;
}

} // namespace erodem::physics::test
