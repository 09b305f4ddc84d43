// SPDX-License-Identifier: MIT
// Plain-text tables with aligned columns (the report's printed form).
#pragma once
#include <string>
#include <vector>

namespace crater::study {

class TextTable {
 public:
  explicit TextTable(std::string title) : title_(std::move(title)) {}
  void header(std::vector<std::string> cells) { header_ = std::move(cells); }
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  // The last column is free text: left-aligned, not padded, not counted in the rule's width.
  void freeLastColumn() { free_last_ = true; }
  // First column left-aligned, the others right-aligned.
  std::string str() const;

 private:
  std::string title_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  bool free_last_ = false;
};

// "%.{digits}f", or "-" for a missing value.
std::string fixed(double value, int digits);

}  // namespace crater::study
