// capture::to_image and capture::Demosaicer (effects/bayer.fx through OSMesa) on frames made in
// the test: linear colour ramps, which both bilinear and Malvar-He-Cutler rebuild exactly away
// from the border (the Laplacian correction of a linear signal is zero).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "capture/frame_image.h"
#include "runtime/device.h"

namespace {

float ramp(uint32_t x, uint32_t y, uint32_t c) {
  return c == 0   ? 0.1f + 0.004f * float(x)
         : c == 1 ? 0.3f + 0.002f * float(x + y)
                  : 0.9f - 0.005f * float(y);
}

// A 16-bit Bayer frame of the ramps in `format`'s tile.
capture::Frame bayer_frame(capture::PixelFormat format, uint32_t w, uint32_t h) {
  capture::Frame f;
  f.format = format;
  f.width = w;
  f.height = h;
  f.data.resize(size_t(w) * h * 2);
  int pattern = capture::bayer_pattern(format);
  uint32_t ox = pattern == 1 || pattern == 2, oy = pattern == 1 || pattern == 3;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      uint32_t px = (x + ox) & 1, py = (y + oy) & 1;
      uint32_t c = px == py ? (px == 0 ? 0 : 2) : 1;
      uint16_t v = uint16_t(std::lround(ramp(x, y, c) * 65535.0f));
      std::memcpy(f.data.data() + 2 * (size_t(y) * w + x), &v, 2);
    }
  return f;
}

TEST(FrameImage, MonoAndRgbFramesScaleToOne) {
  capture::Frame f;
  f.format = capture::PixelFormat::Mono16;
  f.width = 2;
  f.height = 1;
  f.data = {0, 0, 0xff, 0xff};
  rt::Image img = capture::to_image(f);
  EXPECT_EQ(img.channels, 1u);
  EXPECT_EQ(img.data[0], 0.0f);
  EXPECT_EQ(img.data[1], 1.0f);
  f.format = capture::PixelFormat::RGB8;
  f.width = 1;
  f.data = {255, 0, 51};
  img = capture::to_image(f);
  EXPECT_EQ(img.channels, 3u);
  EXPECT_FLOAT_EQ(img.data[2], 0.2f);
}

TEST(FrameImage, DemosaicerRebuildsLinearRampsForEveryPatternAndMethod) {
  std::string error;
  auto device = rt::create_device(rt::DeviceKind::OSMesa, error);
  ASSERT_TRUE(device) << error;
  rt::Renderer renderer(*device);
  const uint32_t w = 24, h = 18;
  for (auto method : {capture::DemosaicMethod::Bilinear, capture::DemosaicMethod::Malvar})
    for (bool grey : {false, true}) {
      auto d =
          capture::Demosaicer::create(renderer, FX9_SOURCE_DIR "/effects", method, grey, error);
      ASSERT_TRUE(d) << error;
      for (auto format : {capture::PixelFormat::BayerRGGB16, capture::PixelFormat::BayerBGGR16,
                          capture::PixelFormat::BayerGRBG16, capture::PixelFormat::BayerGBRG16}) {
        ASSERT_EQ(d->run(bayer_frame(format, w, h)), "");
        rt::Image got = d->read_back();
        ASSERT_EQ(got.channels, grey ? 1u : 3u);
        // 16-bit samples: within 1/65535 of the ramp, plus float rounding.
        float worst = 0;
        for (uint32_t y = 2; y + 2 < h; ++y)
          for (uint32_t x = 2; x + 2 < w; ++x) {
            float r = ramp(x, y, 0), g = ramp(x, y, 1), b = ramp(x, y, 2);
            if (grey) {
              worst = std::max(worst,
                               std::abs(got.at(x, y, 0) - (0.299f * r + 0.587f * g + 0.114f * b)));
            } else {
              worst = std::max({worst, std::abs(got.at(x, y, 0) - r), std::abs(got.at(x, y, 1) - g),
                                std::abs(got.at(x, y, 2) - b)});
            }
          }
        EXPECT_LT(worst, 3e-5f) << capture::pixel_format_name(format) << (grey ? " grey" : "");
      }
    }
  auto d = capture::Demosaicer::create(renderer, FX9_SOURCE_DIR "/effects",
                                       capture::DemosaicMethod::Malvar, false, error);
  ASSERT_TRUE(d) << error;
  capture::Frame mono;
  mono.format = capture::PixelFormat::Mono8;
  mono.width = mono.height = 4;
  mono.data.resize(16);
  EXPECT_EQ(d->run(mono), "mono8 frames need no demosaicing");
  capture::Frame tiny = bayer_frame(capture::PixelFormat::BayerRGGB16, 2, 2);
  EXPECT_EQ(d->run(tiny), "a Bayer frame under 3x3");
  EXPECT_FALSE(capture::Demosaicer::create(renderer, "/nonexistent",
                                           capture::DemosaicMethod::Malvar, false, error));
  EXPECT_NE(error.find("/nonexistent/bayer.fx"), std::string::npos) << error;
}

}  // namespace
