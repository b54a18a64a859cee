// A grey image on the host: floats, top row first. The chessboard detector and the corner
// matcher take it; image files are read elsewhere (runtime's image I/O) and converted.
#pragma once

#include <cstddef>
#include <vector>

namespace hostmath {

struct GreyImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // width * height, row-major

  GreyImage() = default;
  GreyImage(int w, int h, float fill = 0.0f)
      : width(w), height(h), pixels(size_t(w) * size_t(h), fill) {}
  float& at(int x, int y) { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  float at(int x, int y) const { return pixels[size_t(y) * size_t(width) + size_t(x)]; }
  // Clamped to the border, so filters need no special cases.
  float clamped(int x, int y) const;
  // Bilinear at a continuous position (pixel centres at integers), clamped to the border.
  float bilinear(double x, double y) const;
};

// Separable Gaussian blur (kernel radius ceil(3 sigma)), borders replicated.
GreyImage gaussian_blur(const GreyImage& image, double sigma);

}  // namespace hostmath
