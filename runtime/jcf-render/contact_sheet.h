#pragma once
// The paper's Table 1 as one picture: styles in columns, molecules in rows, each labelled.

#include <string>
#include <vector>

#include "image.h"

namespace jcf::render_cli {

struct SheetLayout {
  std::vector<std::string> columnLabels;  // styles
  std::vector<std::string> rowLabels;     // molecules
  std::string title;
};

// `cells[row][column]`, all the same size. A header row with the column labels and a left
// column with the row labels frame them; a thin gap separates the cells.
Image composeSheet(const SheetLayout& layout, const std::vector<std::vector<Image>>& cells);

}  // namespace jcf::render_cli
