#include "hostmath/grey_image.h"

#include <algorithm>
#include <cmath>

namespace hostmath {

float GreyImage::clamped(int x, int y) const {
  return at(std::clamp(x, 0, width - 1), std::clamp(y, 0, height - 1));
}

float GreyImage::bilinear(double x, double y) const {
  double fx = std::floor(x), fy = std::floor(y);
  int x0 = int(fx), y0 = int(fy);
  double ax = x - fx, ay = y - fy;
  double top = (1 - ax) * clamped(x0, y0) + ax * clamped(x0 + 1, y0);
  double bottom = (1 - ax) * clamped(x0, y0 + 1) + ax * clamped(x0 + 1, y0 + 1);
  return float((1 - ay) * top + ay * bottom);
}

GreyImage gaussian_blur(const GreyImage& image, double sigma) {
  if (sigma <= 0 || image.pixels.empty()) return image;
  int radius = int(std::ceil(3 * sigma));
  std::vector<float> kernel(size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i)
    sum += kernel[size_t(i + radius)] = float(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (float& k : kernel) k = float(k / sum);
  GreyImage horizontal(image.width, image.height), out(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      float acc = 0;
      for (int i = -radius; i <= radius; ++i) acc += kernel[size_t(i + radius)] * image.clamped(x + i, y);
      horizontal.at(x, y) = acc;
    }
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      float acc = 0;
      for (int i = -radius; i <= radius; ++i)
        acc += kernel[size_t(i + radius)] * horizontal.clamped(x, y + i);
      out.at(x, y) = acc;
    }
  return out;
}

}  // namespace hostmath
