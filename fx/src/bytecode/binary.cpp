// fx/binary.h: recognising binaries by their magic, and stand-alone shader bytecode as an
// effect (the fx_2_0 container lives in effect_binary.cpp).
#include "fx/binary.h"

#include <cstring>

#include "effect_binary.h"
#include "load_caches.h"
#include "shader_bytecode.h"

namespace fx {

namespace {

uint32_t word_at(std::string_view b, size_t at) {
  uint32_t v = 0;
  if (at + 4 <= b.size()) std::memcpy(&v, b.data() + at, 4);
  return v;
}

bool starts(std::string_view b, const char* magic, size_t n) {
  return b.size() >= n && std::memcmp(b.data(), magic, n) == 0;
}

}  // namespace

BinaryFormat detect_binary(std::string_view bytes) {
  if (bytes.size() < 4) return BinaryFormat::None;
  uint32_t w = word_at(bytes, 0);
  if (w == bytecode::kEffectMagic) return BinaryFormat::Effect;
  if (starts(bytes, "XNB", 3) && (bytes[3] == 'w' || bytes[3] == 'x' || bytes[3] == 'd'))
    return BinaryFormat::Xna;
  if (w == bytecode::kFnaMagic) return BinaryFormat::Fna;
  // A shader's version token: 0xFFFE/0xFFFF in the high word, a major version 1..3. Text never
  // starts with these bytes (0xFE 0xFF would be a UTF-16 BE byte-order mark only at offset 0-1).
  uint32_t major = (w >> 8) & 0xff;
  if ((w >> 16) == 0xfffe && major >= 1 && major <= 3) return BinaryFormat::VertexShader;
  if ((w >> 16) == 0xffff && major >= 1 && major <= 3) return BinaryFormat::PixelShader;
  return BinaryFormat::None;
}

std::string describe_foreign_binary(std::string_view b) {
  struct Magic {
    const char* bytes;
    size_t n;
    const char* what;
  };
  static const Magic kMagics[] = {
      {"DXBC", 4, "D3D10+ shader bytecode (DXBC), which fx9 does not read"},
      {"\x89PNG", 4, "a PNG image"},
      {"\xff\xd8\xff", 3, "a JPEG image"},
      {"GIF8", 4, "a GIF image"},
      {"DDS ", 4, "a DDS texture"},
      {"BM", 2, "a BMP image"},
      {"PK\x03\x04", 4, "a ZIP archive"},
      {"\x1f\x8b", 2, "gzip-compressed data"},
      {"\x7f" "ELF", 4, "an ELF executable or library"},
      {"MZ", 2, "a Windows executable or DLL"},
      {"%PDF", 4, "a PDF document"},
      {"\x03\x02\x23\x07", 4, "SPIR-V"},
  };
  for (const Magic& m : kMagics)
    if (starts(b, m.bytes, m.n)) return m.what;
  if (b.size() >= 4 && word_at(b, 0) == bytecode::kEffectMagic10)
    return "a D3D10 effect binary (fx_4_0), which fx9 does not read";
  // UTF-16 text holds NUL bytes in every other place; anything else with NULs or control
  // characters is not text.
  bool utf16 = b.size() >= 2 && ((uint8_t(b[0]) == 0xff && uint8_t(b[1]) == 0xfe) ||
                                 (uint8_t(b[0]) == 0xfe && uint8_t(b[1]) == 0xff) ||
                                 (b[0] == 0 && b[1] != 0) || (b[0] != 0 && b[1] == 0));
  if (utf16) return "";
  for (size_t i = 0; i < b.size() && i < 4096; ++i) {
    unsigned char c = static_cast<unsigned char>(b[i]);
    if (c == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v'))
      return "binary data (a control byte 0x" +
             std::string(1, "0123456789abcdef"[c >> 4]) + "0123456789abcdef"[c & 15] +
             " at offset " + std::to_string(i) + "), not an effect, shader or compiled effect fx9 knows";
  }
  return "";
}

namespace {

bool decompile(std::string_view bytes, const std::string& name, std::string& source,
               std::string& error) {
  bytecode::Error e;
  switch (detect_binary(bytes)) {
    case BinaryFormat::VertexShader:
    case BinaryFormat::PixelShader: {
      auto s = bytecode::decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), e);
      if (!s || !bytecode::check_profile(*s, e)) {
        error = e.format();
        return false;
      }
      source = bytecode::standalone_shader_source(*s, name);
      return true;
    }
    case BinaryFormat::Effect:
    case BinaryFormat::Xna:
    case BinaryFormat::Fna: {
      auto fxb = bytecode::load_effect_binary(bytes, e);
      if (!fxb) {
        error = e.format();
        return false;
      }
      return bytecode::effect_source(*fxb, name, source, error);
    }
    case BinaryFormat::None: break;
  }
  std::string what = describe_foreign_binary(bytes);
  error = "not a compiled effect or shader" + (what.empty() ? std::string() : ": " + what);
  return false;
}

LoadCache<std::string>& decompile_cache() {
  static LoadCache<std::string> cache(LoadCache<std::string>::kUnbounded, size_t(64) << 20);
  return cache;
}

}  // namespace

void clear_decompile_cache() {
  decompile_cache().clear();
}

bool binary_to_effect_source(std::string_view bytes, const std::string& name, std::string& source,
                             std::string& error) {
  // A compiled effect loaded again (D3DXCreateEffect on the same blob, fx9 view reloading)
  // decompiles to the same source: kept per process, keyed by the bytes and the name the source
  // carries, up to 64 MiB of them. Errors are not kept (they are cheap and name offsets).
  std::string key(bytes);
  key += '\0';
  key += name;
  if (auto hit = decompile_cache().find(key)) {
    source = std::move(*hit);
    return true;
  }
  if (!decompile(bytes, name, source, error)) return false;
  size_t size = key.size() + source.size();
  decompile_cache().insert(std::move(key), source, size);
  return true;
}

bool disassemble_binary(std::string_view bytes, std::string& text, std::string& error) {
  bytecode::Error e;
  switch (detect_binary(bytes)) {
    case BinaryFormat::VertexShader:
    case BinaryFormat::PixelShader: {
      auto s = bytecode::decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), e);
      if (!s || !bytecode::check_profile(*s, e)) {
        error = e.format();
        return false;
      }
      text = bytecode::to_assembly(*s);
      return true;
    }
    case BinaryFormat::Effect:
    case BinaryFormat::Xna:
    case BinaryFormat::Fna: {
      auto fxb = bytecode::load_effect_binary(bytes, e);
      if (!fxb) {
        error = e.format();
        return false;
      }
      text = bytecode::disassemble_effect(*fxb);
      return true;
    }
    case BinaryFormat::None: break;
  }
  std::string what = describe_foreign_binary(bytes);
  error = "not a compiled effect or shader (expected an fx_2_0 effect, 0xFEFF0901, a vs/ps version "
          "token, XNB or FNA)" +
          (what.empty() ? std::string() : ": it looks like " + what);
  return false;
}

}  // namespace fx
