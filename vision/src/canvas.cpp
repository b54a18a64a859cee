#include "vision/canvas.h"

#include <cairo.h>
#include <algorithm>
#include <cmath>

namespace vision {

struct Canvas::Cairo {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  ~Cairo() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
};

namespace {

uint8_t to_byte(float v) {
  return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

void set_colour(cairo_t* cr, Colour c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

}  // namespace

Canvas::Canvas(uint32_t width, uint32_t height, Colour background)
    : cairo_(std::make_unique<Cairo>()), width_(width), height_(height) {
  cairo_->surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(width), int(height));
  cairo_->cr = cairo_create(cairo_->surface);
  // D3D9 pixel centres sit at integers, cairo's at +0.5.
  cairo_translate(cairo_->cr, 0.5, 0.5);
  fill_rectangle(-0.5, -0.5, width, height, background);
}

Canvas::~Canvas() = default;

void Canvas::paste(const rt::Image& image, int x0, int y0) {
  cairo_surface_flush(cairo_->surface);
  unsigned char* base = cairo_image_surface_get_data(cairo_->surface);
  int stride = cairo_image_surface_get_stride(cairo_->surface);
  rt::Image rgb = image.with_channels(3);
  for (uint32_t y = 0; y < rgb.height; ++y) {
    long ty = long(y) + y0;
    if (ty < 0 || ty >= long(height_)) continue;
    auto* row = reinterpret_cast<uint32_t*>(base + ty * stride);
    for (uint32_t x = 0; x < rgb.width; ++x) {
      long tx = long(x) + x0;
      if (tx < 0 || tx >= long(width_)) continue;
      row[tx] = uint32_t(to_byte(rgb.at(x, y, 0))) << 16 | uint32_t(to_byte(rgb.at(x, y, 1))) << 8 |
                to_byte(rgb.at(x, y, 2));
    }
  }
  cairo_surface_mark_dirty(cairo_->surface);
}

void Canvas::line(double x0, double y0, double x1, double y1, Colour colour, double width) {
  cairo_t* cr = cairo_->cr;
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

void Canvas::circle(double cx, double cy, double radius, Colour colour, double width) {
  cairo_t* cr = cairo_->cr;
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_new_sub_path(cr);
  cairo_arc(cr, cx, cy, radius, 0, 2 * M_PI);
  cairo_stroke(cr);
}

void Canvas::fill_rectangle(double x, double y, double width, double height, Colour colour) {
  cairo_t* cr = cairo_->cr;
  set_colour(cr, colour);
  cairo_rectangle(cr, x, y, width, height);
  cairo_fill(cr);
}

void Canvas::text(double x, double y, const std::string& text, Colour colour, double size) {
  cairo_t* cr = cairo_->cr;
  set_colour(cr, colour);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, text.c_str());
}

rt::Image Canvas::image() const {
  cairo_surface_flush(cairo_->surface);
  const unsigned char* base = cairo_image_surface_get_data(cairo_->surface);
  int stride = cairo_image_surface_get_stride(cairo_->surface);
  rt::Image out(width_, height_, 3);
  for (uint32_t y = 0; y < height_; ++y) {
    auto* row = reinterpret_cast<const uint32_t*>(base + long(y) * stride);
    for (uint32_t x = 0; x < width_; ++x)
      for (uint32_t c = 0; c < 3; ++c)
        out.at(x, y, c) = float((row[x] >> (16 - 8 * c)) & 0xff) / 255.0f;
  }
  return out;
}

}  // namespace vision
