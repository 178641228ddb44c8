#include "render/contact_sheet.h"

#include <algorithm>

namespace htamp::render {

std::vector<int> thin_evenly(int count, int max_tiles) {
  std::vector<int> keep;
  if (count <= 0) return keep;
  if (count <= max_tiles || max_tiles < 2) {
    for (int i = 0; i < std::min(count, std::max(max_tiles, 1)); ++i) keep.push_back(i);
    return keep;
  }
  for (int k = 0; k < max_tiles; ++k) keep.push_back(static_cast<int>((static_cast<long>(k) * (count - 1)) / (max_tiles - 1)));
  return keep;
}

Image compose_contact_sheet(const std::vector<Image>& frames, const ContactSheetLayout& layout) {
  const std::vector<int> keep = thin_evenly(static_cast<int>(frames.size()), layout.max_tiles);
  const int n = static_cast<int>(keep.size());
  const int cols = std::max(1, std::min(layout.columns, n));
  const int rows = std::max(1, (n + cols - 1) / cols);
  const int g = layout.gap;
  Image sheet(g + cols * (layout.tile_width + g), g + rows * (layout.tile_height + g), 40);
  for (int k = 0; k < n; ++k) {
    const int x = g + (k % cols) * (layout.tile_width + g);
    const int y = g + (k / cols) * (layout.tile_height + g);
    paste(sheet, resized(frames[keep[k]], layout.tile_width, layout.tile_height), x, y);
  }
  return sheet;
}

}  // namespace htamp::render
