// Key frames of a run side by side in one picture, read left to right, top to bottom.
#pragma once

#include <vector>

#include "render/image.h"

namespace htamp::render {

struct ContactSheetLayout {
  int columns = 4;
  int tile_width = 400;   // each key frame is scaled to this size
  int tile_height = 300;
  int gap = 6;            // pixels between tiles and around the sheet
  int max_tiles = 24;     // more key frames are thinned evenly (first and last are kept)
};

// Indices of the frames kept when `count` frames are thinned to at most `max_tiles`.
std::vector<int> thin_evenly(int count, int max_tiles);

Image compose_contact_sheet(const std::vector<Image>& frames, const ContactSheetLayout& layout = {});

}  // namespace htamp::render
