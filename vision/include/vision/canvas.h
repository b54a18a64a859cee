// Pictures a person looks at (corner overlays, rectification proofs), drawn with cairo over
// fx9's float images: antialiased lines, circles and text. Coordinates are D3D9 pixel
// coordinates (pixel centres at integers), as the corner lists and matches use.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "runtime/image.h"

namespace vision {

struct Colour {
  double r, g, b, a = 1.0;
};

class Canvas {
 public:
  // A canvas of width x height filled with `background`.
  Canvas(uint32_t width, uint32_t height, Colour background);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // Copies `image` (grey or colour, 0..1) with its top-left pixel at (x, y).
  void paste(const rt::Image& image, int x, int y);
  void line(double x0, double y0, double x1, double y1, Colour colour, double width = 1.0);
  void circle(double cx, double cy, double radius, Colour colour, double width = 1.5);
  void fill_rectangle(double x, double y, double width, double height, Colour colour);
  // Text with its baseline starting at (x, y), `size` pixels high (DejaVu Sans, or the
  // fontconfig default).
  void text(double x, double y, const std::string& text, Colour colour, double size = 14.0);

  // The picture as an RGB image.
  rt::Image image() const;
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  struct Cairo;
  std::unique_ptr<Cairo> cairo_;
  uint32_t width_, height_;
};

}  // namespace vision
