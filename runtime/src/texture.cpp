#include "runtime/texture.h"

#include <algorithm>
#include <cmath>

#include "fx/token.h"
#include "runtime/gl_state.h"

namespace rt {

namespace {
// 8-bit colour formats are stored sRGB-capable, so a sampler's SRGBTexture can switch decoding
// on (GL_TEXTURE_SRGB_DECODE_EXT); samplers default to skipping it, which reads the bytes as is.
constexpr FormatInfo kFormats[] = {
    {"A8R8G8B8", GL_SRGB8_ALPHA8, GL_RGBA, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA}, 4},
    {"X8R8G8B8", GL_SRGB8_ALPHA8, GL_RGBA, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ONE}, 4},
    {"L8", GL_R8, GL_RED, GL_FLOAT, {GL_RED, GL_RED, GL_RED, GL_ONE}, 1},
    {"R32F", GL_R32F, GL_RED, GL_FLOAT, {GL_RED, GL_ONE, GL_ONE, GL_ONE}, 1},
    {"G32R32F", GL_RG32F, GL_RG, GL_FLOAT, {GL_RED, GL_GREEN, GL_ONE, GL_ONE}, 2},
    {"A16B16G16R16F", GL_RGBA16F, GL_RGBA, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA}, 4},
    {"A32B32G32R32F", GL_RGBA32F, GL_RGBA, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA}, 4},
    // Signed formats: host images hold U, V, W, Q (or U, V, L) as floats in [-1, 1]. L6V5U5 and
    // X8L8V8U8 keep L in the blue channel of an 8-bit signed-normalized texture (L >= 0: 7 bits).
    {"V8U8", GL_RG8_SNORM, GL_RG, GL_FLOAT, {GL_RED, GL_GREEN, GL_ONE, GL_ONE}, 2},
    {"Q8W8V8U8", GL_RGBA8_SNORM, GL_RGBA, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA}, 4},
    {"L6V5U5", GL_RGB8_SNORM, GL_RGB, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ONE}, 3},
    {"X8L8V8U8", GL_RGB8_SNORM, GL_RGB, GL_FLOAT, {GL_RED, GL_GREEN, GL_BLUE, GL_ONE}, 3},
    {"L16", GL_R16, GL_RED, GL_FLOAT, {GL_RED, GL_RED, GL_RED, GL_ONE}, 1},
};
}  // namespace

const FormatInfo& decode_format(Format f) {
  return kFormats[size_t(f)];
}

bool parse_format(const std::string& name, Format& f) {
  std::string n = name;
  if (n.rfind("D3DFMT_", 0) == 0) n = n.substr(7);
  for (size_t i = 0; i < std::size(kFormats); ++i)
    if (fx::iequals(n, kFormats[i].name)) {
      f = Format(i);
      return true;
    }
  return false;
}

Texture::Texture(const Device& device, TextureType type, Format format, uint32_t width,
                 uint32_t height, uint32_t depth, uint32_t levels)
    : gl_(device.gl()),
      application_context_(!device.owns_context()),
      type_(type),
      format_(format),
      width_(width),
      height_(height),
      depth_(type == TextureType::Tex3D ? depth : 1) {
  uint32_t largest = std::max({width, height, depth_});
  uint32_t full = 1;
  while ((largest >> full) > 0) ++full;
  levels_ = levels == 0 ? full : std::min(levels, full);
  auto kept = keep_gl_state_if(application_context_, gl_);
  const FormatInfo& fi = decode_format(format);
  gl_.GenTextures(1, &id_);
  GLenum t = target();
  gl_.BindTexture(t, id_);
  for (uint32_t l = 0; l < levels_; ++l) {
    GLsizei w = GLsizei(std::max(1u, width >> l)), h = GLsizei(std::max(1u, height >> l));
    if (type == TextureType::Tex3D) {
      gl_.TexImage3D(t, GLint(l), GLint(fi.internal_format), w, h,
                     GLsizei(std::max(1u, depth_ >> l)), 0, fi.format, fi.type, nullptr);
    } else if (type == TextureType::Cube) {
      for (GLenum face = 0; face < 6; ++face)
        gl_.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, GLint(l), GLint(fi.internal_format),
                       w, h, 0, fi.format, fi.type, nullptr);
    } else {
      gl_.TexImage2D(t, GLint(l), GLint(fi.internal_format), w, h, 0, fi.format, fi.type, nullptr);
    }
  }
  gl_.TexParameteri(t, GL_TEXTURE_MAX_LEVEL, GLint(levels_ - 1));
  gl_.TexParameteri(t, GL_TEXTURE_SWIZZLE_R, fi.swizzle[0]);
  gl_.TexParameteri(t, GL_TEXTURE_SWIZZLE_G, fi.swizzle[1]);
  gl_.TexParameteri(t, GL_TEXTURE_SWIZZLE_B, fi.swizzle[2]);
  gl_.TexParameteri(t, GL_TEXTURE_SWIZZLE_A, fi.swizzle[3]);
  gl_.BindTexture(t, 0);
}

Texture::~Texture() {
  if (id_) gl_.DeleteTextures(1, &id_);
}

GLenum Texture::target() const {
  switch (type_) {
    case TextureType::Cube:
      return GL_TEXTURE_CUBE_MAP;
    case TextureType::Tex3D:
      return GL_TEXTURE_3D;
    default:
      return GL_TEXTURE_2D;
  }
}

std::string Texture::upload(const Image& image, uint32_t level, uint32_t face) {
  auto kept = keep_gl_state_if(application_context_, gl_);
  uint32_t w = std::max(1u, width_ >> level), h = std::max(1u, height_ >> level);
  if (level >= levels_) return "mip level " + std::to_string(level) + " does not exist";
  uint32_t rows = type_ == TextureType::Tex3D ? h * std::max(1u, depth_ >> level) : h;
  if (image.width != w || image.height != rows)
    return "image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
           ", texture level is " + std::to_string(w) + "x" + std::to_string(rows);
  const FormatInfo& fi = decode_format(format_);
  Image conv = image.channels == fi.channels ? image : image.with_channels(fi.channels);
  // X8R8G8B8 stores alpha 1, so a target made of it blends DESTALPHA with 1 (renderer.cpp).
  if (format_ == Format::X8R8G8B8)
    for (size_t i = 3; i < conv.data.size(); i += 4) conv.data[i] = 1.0f;
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLenum t = target();
  gl_.BindTexture(t, id_);
  if (type_ == TextureType::Tex3D) {
    // A 3D image arrives as its slices stacked vertically: height * depth rows.
    uint32_t d = std::max(1u, depth_ >> level);
    (void)face;
    gl_.TexImage3D(t, GLint(level), GLint(fi.internal_format), GLsizei(w), GLsizei(h), GLsizei(d),
                   0, fi.format, GL_FLOAT, conv.data.data());
    gl_.BindTexture(t, 0);
    std::string err = take_gl_errors(gl_);
    return err.empty() ? "" : "texture upload failed: " + err;
  }
  GLenum target_face = type_ == TextureType::Cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : t;
  gl_.TexSubImage2D(target_face, GLint(level), 0, 0, GLsizei(w), GLsizei(h), fi.format, GL_FLOAT,
                    conv.data.data());
  gl_.BindTexture(t, 0);
  std::string err = take_gl_errors(gl_);
  return err.empty() ? "" : "texture upload failed: " + err;
}

std::string Texture::upload_raw(const void* samples, size_t bytes) {
  if (type_ != TextureType::Tex2D || (format_ != Format::L8 && format_ != Format::L16))
    return std::string("raw samples upload into L8 or L16 2D textures only, not ") +
           decode_format(format_).name;
  size_t sample = format_ == Format::L16 ? 2 : 1;
  if (bytes != size_t(width_) * height_ * sample)
    return std::to_string(bytes) + " bytes of samples for a " + std::to_string(width_) + "x" +
           std::to_string(height_) + " " + decode_format(format_).name + " texture (" +
           std::to_string(size_t(width_) * height_ * sample) + " expected)";
  auto kept = keep_gl_state_if(application_context_, gl_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.BindTexture(GL_TEXTURE_2D, id_);
  gl_.TexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(width_), GLsizei(height_), GL_RED,
                    format_ == Format::L16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE, samples);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  std::string err = take_gl_errors(gl_);
  return err.empty() ? "" : "texture upload failed: " + err;
}

Image Texture::download(uint32_t level, uint32_t face) const {
  auto kept = keep_gl_state_if(application_context_, gl_);
  const FormatInfo& fi = decode_format(format_);
  uint32_t w = std::max(1u, width_ >> level), h = std::max(1u, height_ >> level);
  Image out(w, h * (type_ == TextureType::Tex3D ? std::max(1u, depth_ >> level) : 1), fi.channels);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  GLenum t = target();
  gl_.BindTexture(t, id_);
  GLenum target_face = type_ == TextureType::Cube ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : t;
  gl_.GetTexImage(target_face, GLint(level), fi.format, GL_FLOAT, out.data.data());
  gl_.BindTexture(t, 0);
  return out;
}

void Texture::generate_mipmaps() {
  auto kept = keep_gl_state_if(application_context_, gl_);
  gl_.BindTexture(target(), id_);
  gl_.GenerateMipmap(target());
  gl_.BindTexture(target(), 0);
}

}  // namespace rt
