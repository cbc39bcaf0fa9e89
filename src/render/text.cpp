// Text labels with stb_easy_font: it turns a string into axis-aligned quads, which are
// filled here as rectangles (so no rasteriser is needed).
#include "sharplines/render.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace sharplines {

int text_width(const std::string& text, int scale) {
  std::vector<char> s(text.begin(), text.end());
  s.push_back('\0');
  return stb_easy_font_width(s.data()) * scale;
}

int draw_text(Image& image, int x, int y, const std::string& text, Rgb colour, int scale) {
  std::vector<char> s(text.begin(), text.end());
  s.push_back('\0');
  // About 270 bytes per character is stb_easy_font's worst case.
  std::vector<char> buffer(300 * (text.size() + 1));
  unsigned char rgba[4] = {colour[0], colour[1], colour[2], 255};
  const int quads = stb_easy_font_print(0, 0, s.data(), rgba, buffer.data(), static_cast<int>(buffer.size()));
  for (int q = 0; q < quads; ++q) {
    float v[4][4];  // x y z + colour bytes, per vertex of the quad
    std::memcpy(v, buffer.data() + q * 64, 64);
    float qx0 = v[0][0], qx1 = v[0][0], qy0 = v[0][1], qy1 = v[0][1];
    for (int k = 1; k < 4; ++k)
      qx0 = std::min(qx0, v[k][0]), qx1 = std::max(qx1, v[k][0]), qy0 = std::min(qy0, v[k][1]), qy1 = std::max(qy1, v[k][1]);
    const int px0 = std::max(x + static_cast<int>(qx0 * scale), 0), px1 = std::min(x + static_cast<int>(qx1 * scale), image.width);
    const int py0 = std::max(y + static_cast<int>(qy0 * scale), 0), py1 = std::min(y + static_cast<int>(qy1 * scale), image.height);
    for (int py = py0; py < py1; ++py)
      for (int px = px0; px < px1; ++px) image.set(px, py, colour);
  }
  return text_width(text, scale);
}

}  // namespace sharplines
