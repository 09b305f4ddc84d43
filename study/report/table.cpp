// SPDX-License-Identifier: MIT
#include "crater/study/table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace crater::study {

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string TextTable::str() const {
  std::vector<std::size_t> widths;
  auto measure = [&](const std::vector<std::string>& cells) {
    if (widths.size() < cells.size()) widths.resize(cells.size(), 0);
    for (std::size_t i = 0; i < cells.size(); ++i) widths[i] = std::max(widths[i], cells[i].size());
  };
  measure(header_);
  for (const auto& r : rows_) measure(r);
  std::ostringstream out;
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t i = 0; i < widths.size(); ++i) {
      const std::string cell = i < cells.size() ? cells[i] : "";
      const bool free = free_last_ && i + 1 == widths.size();
      const std::string pad(free ? 0 : widths[i] - cell.size(), ' ');
      text += (i == 0 ? "" : "  ") + (i == 0 || free ? cell + pad : pad + cell);
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out << text << "\n";
  };
  out << title_ << "\n";
  std::size_t total = 0;
  for (std::size_t i = 0; i < widths.size(); ++i)
    if (!(free_last_ && i + 1 == widths.size())) total += widths[i] + 2;
  if (!header_.empty()) {
    line(header_);
    out << std::string(total > 2 ? total - 2 : 0, '-') << "\n";
  }
  for (const auto& r : rows_) line(r);
  return out.str();
}

}  // namespace crater::study
