#include "capture/frame.h"

#include <cctype>
#include <iterator>

namespace capture {

namespace {
constexpr const char* kNames[] = {"mono8",        "mono16",       "bayer_rggb8",  "bayer_bggr8",
                                  "bayer_grbg8",  "bayer_gbrg8",  "bayer_rggb16", "bayer_bggr16",
                                  "bayer_grbg16", "bayer_gbrg16", "rgb8"};
bool same_letters(const std::string& a, const char* b) {
  size_t i = 0;
  for (; i < a.size() && b[i]; ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return i == a.size() && !b[i];
}
}  // namespace

const char* pixel_format_name(PixelFormat f) {
  return kNames[size_t(f)];
}

bool parse_pixel_format(const std::string& name, PixelFormat& f) {
  for (size_t i = 0; i < std::size(kNames); ++i)
    if (same_letters(name, kNames[i])) {
      f = PixelFormat(i);
      return true;
    }
  return false;
}

uint32_t bytes_per_pixel(PixelFormat f) {
  if (f == PixelFormat::RGB8) return 3;
  return f == PixelFormat::Mono16 || f >= PixelFormat::BayerRGGB16 ? 2 : 1;
}

bool is_bayer(PixelFormat f) {
  return bayer_pattern(f) >= 0;
}

int bayer_pattern(PixelFormat f) {
  if (f >= PixelFormat::BayerRGGB8 && f <= PixelFormat::BayerGBRG8)
    return int(f) - int(PixelFormat::BayerRGGB8);
  if (f >= PixelFormat::BayerRGGB16 && f <= PixelFormat::BayerGBRG16)
    return int(f) - int(PixelFormat::BayerRGGB16);
  return -1;
}

const char* timestamp_clock_name(TimestampClock c) {
  return c == TimestampClock::Camera ? "camera" : "arrival";
}

}  // namespace capture
