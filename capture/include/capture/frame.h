// A raw camera frame as it arrives: its pixel format (mono or Bayer-tiled, 8 or 16 bits, or RGB
// from decoded video), size, timestamp and where the timestamp comes from.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace capture {

enum class PixelFormat {
  Mono8,
  Mono16,
  BayerRGGB8,
  BayerBGGR8,
  BayerGRBG8,
  BayerGBRG8,
  BayerRGGB16,
  BayerBGGR16,
  BayerGRBG16,
  BayerGBRG16,
  RGB8  // decoded colour video, 3 bytes a pixel
};

// "mono8", "bayer_rggb16", "rgb8"; parse_pixel_format accepts these names (any case).
const char* pixel_format_name(PixelFormat f);
bool parse_pixel_format(const std::string& name, PixelFormat& f);
uint32_t bytes_per_pixel(PixelFormat f);  // 1, 2 or 3
bool is_bayer(PixelFormat f);
// The Bayer tile as effects/bayer.fx's bayerPattern numbers it: 0 RGGB, 1 BGGR, 2 GRBG, 3 GBRG;
// -1 for mono and RGB.
int bayer_pattern(PixelFormat f);

// Where a timestamp comes from: the camera's own clock (exposure time, buffer PTS of a file) or
// the host's steady clock when the frame arrived (a source that gives none).
enum class TimestampClock { Camera, Arrival };
const char* timestamp_clock_name(TimestampClock c);  // "camera", "arrival"

struct Frame {
  PixelFormat format = PixelFormat::Mono8;
  uint32_t width = 0, height = 0;
  int64_t timestamp_ns = 0;
  TimestampClock clock = TimestampClock::Camera;
  uint64_t sequence = 0;      // the source's frame counter, from 0
  int64_t arrival_ns = 0;     // steady clock when PairedCapture received it (for latency)
  std::vector<uint8_t> data;  // rows packed, 16-bit samples native-endian
};

}  // namespace capture
