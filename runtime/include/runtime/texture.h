// Textures and render targets in the formats D3D9 image processing uses, mapped to GL formats
// with the swizzles that make sampling return what D3D9 returns.
#pragma once

#include <cstdint>
#include <string>

#include "runtime/device.h"
#include "runtime/image.h"

namespace rt {

// The signed (bump-map) formats V8U8 .. X8L8V8U8 are textures only; they sample as D3D9 reads
// them: U, V (and W, Q) in [-1, 1], L in [0, 1], missing channels 1. L16 holds 16-bit raw camera
// frames (mono16, Bayer 16) as they arrive.
enum class Format {
  A8R8G8B8, X8R8G8B8, L8, R32F, G32R32F, A16B16G16R16F, A32B32G32R32F,
  V8U8, Q8W8V8U8, L6V5U5, X8L8V8U8, L16
};
enum class TextureType { Tex2D, Cube, Tex3D };

struct FormatInfo {
  const char* name;  // D3D9's, without D3DFMT_
  GLenum internal_format, format, type;
  GLint swizzle[4];
  uint32_t channels;  // in host images
};

const FormatInfo& decode_format(Format f);
bool parse_format(const std::string& name,
                  Format& f);  // "A8R8G8B8", "R32F", ... (D3DFMT_ optional)

class Texture {
 public:
  // levels 0: a full mip chain. Throws nothing; check valid()/error().
  Texture(const Device& device, TextureType type, Format format, uint32_t width, uint32_t height,
          uint32_t depth = 1, uint32_t levels = 1);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  // Uploads a host image (its channels are mapped to the format's). face: cube face or 3D slice.
  std::string upload(const Image& image, uint32_t level = 0, uint32_t face = 0);
  // Uploads level 0 of an L8 or L16 2D texture from samples as a camera delivers them: width x
  // height bytes (L8) or native-endian uint16_t (L16), rows packed; `bytes` is checked.
  std::string upload_raw(const void* samples, size_t bytes);
  // Reads back level 0 (cube: `face`) as floats with the format's channel count.
  Image download(uint32_t level = 0, uint32_t face = 0) const;
  void generate_mipmaps();

  GLuint id() const { return id_; }
  GLenum target() const;
  TextureType type() const { return type_; }
  Format format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t depth() const { return depth_; }
  uint32_t levels() const { return levels_; }

 private:
  const Gl& gl_;
  bool application_context_;  // put the application's bindings back after each call
  GLuint id_ = 0;
  TextureType type_;
  Format format_;
  uint32_t width_, height_, depth_, levels_;
};

}  // namespace rt
