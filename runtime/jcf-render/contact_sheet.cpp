#include "contact_sheet.h"

#include <algorithm>

#include "label_font.h"

namespace jcf::render_cli {
namespace {

constexpr Rgba kPaper{250, 250, 250, 255}, kInk{24, 24, 24, 255}, kRule{200, 200, 200, 255};
constexpr int kGap = 4, kMargin = 12, kScale = 2;

}  // namespace

Image composeSheet(const SheetLayout& layout, const std::vector<std::vector<Image>>& cells) {
  const int cellW = cells.empty() || cells[0].empty() ? 1 : cells[0][0].width;
  const int cellH = cells.empty() || cells[0].empty() ? 1 : cells[0][0].height;
  const int columns = static_cast<int>(layout.columnLabels.size());
  const int rows = static_cast<int>(layout.rowLabels.size());
  int labelW = 0;
  for (const auto& l : layout.rowLabels) labelW = std::max(labelW, textWidth(l, kScale));
  const int titleH = layout.title.empty() ? 0 : textHeight(kScale) + kMargin;
  const int headerH = textHeight(kScale) + kMargin;
  const int left = kMargin + labelW + kMargin, top = kMargin + titleH + headerH;
  Image sheet(left + columns * (cellW + kGap) - kGap + kMargin,
              top + rows * (cellH + kGap) - kGap + kMargin, kPaper);
  if (!layout.title.empty()) drawText(sheet, kMargin, kMargin, layout.title, kScale, kInk);
  for (int c = 0; c < columns; ++c) {
    const std::string& label = layout.columnLabels[static_cast<std::size_t>(c)];
    const int x = left + c * (cellW + kGap) + (cellW - textWidth(label, kScale)) / 2;
    drawText(sheet, x, kMargin + titleH, label, kScale, kInk);
  }
  for (int r = 0; r < rows; ++r) {
    const int y = top + r * (cellH + kGap);
    drawText(sheet, kMargin, y + (cellH - textHeight(kScale)) / 2,
             layout.rowLabels[static_cast<std::size_t>(r)], kScale, kInk);
    for (int c = 0; c < columns; ++c) {
      const int x = left + c * (cellW + kGap);
      sheet.fillRect(x - 1, y - 1, cellW + 2, cellH + 2, kRule);
      const auto& row = cells[static_cast<std::size_t>(r)];
      if (static_cast<std::size_t>(c) < row.size())
        sheet.paste(row[static_cast<std::size_t>(c)], x, y);
    }
  }
  return sheet;
}

}  // namespace jcf::render_cli
