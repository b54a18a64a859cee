#include "fx/diagnostics.h"

#include <algorithm>

namespace fx {

namespace {

void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

std::string utf16_to_utf8(std::string_view bytes, bool big_endian) {
  std::string out;
  out.reserve(bytes.size() / 2);
  auto unit = [&](size_t i) {
    auto a = uint8_t(bytes[i]), b = uint8_t(bytes[i + 1]);
    return uint32_t(big_endian ? (a << 8 | b) : (b << 8 | a));
  };
  for (size_t i = 0; i + 1 < bytes.size(); i += 2) {
    uint32_t cp = unit(i);
    if (cp >= 0xD800 && cp < 0xDC00 && i + 3 < bytes.size()) {
      uint32_t lo = unit(i + 2);
      if (lo >= 0xDC00 && lo < 0xE000) {
        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
        i += 2;
      }
    }
    append_utf8(out, cp);
  }
  return out;
}

// UTF-16 without a byte-order mark: ASCII text has a zero in every other byte.
bool looks_like_bomless_utf16(std::string_view t, bool& big_endian) {
  size_t n = std::min<size_t>(t.size() & ~size_t(1), 64);
  if (n < 4) return false;
  size_t zero_even = 0, zero_odd = 0;
  for (size_t i = 0; i < n; ++i)
    if (t[i] == '\0') ++(i % 2 ? zero_odd : zero_even);
  if (zero_odd == n / 2 && zero_even == 0) return big_endian = false, true;
  if (zero_even == n / 2 && zero_odd == 0) return big_endian = true, true;
  return false;
}

}  // namespace

std::string decode_source_text(std::string text) {
  std::string_view t(text);
  bool big_endian = false;
  if (t.size() >= 3 && t.substr(0, 3) == "\xEF\xBB\xBF") {
    text.erase(0, 3);
  } else if (t.size() >= 2 && (t.substr(0, 2) == "\xFF\xFE" || t.substr(0, 2) == "\xFE\xFF")) {
    text = utf16_to_utf8(t.substr(2), t[0] == '\xFE');
  } else if (looks_like_bomless_utf16(t, big_endian)) {
    text = utf16_to_utf8(t, big_endian);
  }
  // Classic Mac line ends (a lone CR) become LF, so lines and // comments end where they should.
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) text[i] = '\n';
  return text;
}

SourceFile::SourceFile(std::string p, std::string t)
    : path(std::move(p)), text(decode_source_text(std::move(t))) {
  line_starts.push_back(0);
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts.push_back(i + 1);
}

std::string_view SourceFile::line(uint32_t line_number) const {
  if (line_number == 0 || line_number > line_starts.size()) return {};
  uint32_t begin = line_starts[line_number - 1];
  uint32_t end =
      line_number < line_starts.size() ? line_starts[line_number] : uint32_t(text.size());
  std::string_view v(text.data() + begin, end - begin);
  while (!v.empty() && (v.back() == '\n' || v.back() == '\r')) v.remove_suffix(1);
  return v;
}

uint32_t SourceManager::add(std::string path, std::string text) {
  files_.push_back(std::make_unique<SourceFile>(std::move(path), std::move(text)));
  return uint32_t(files_.size() - 1);
}

void Diagnostics::error(SourceLoc loc, std::string message) {
  add({Severity::Error, loc, std::move(message)});
}
void Diagnostics::warning(SourceLoc loc, std::string message) {
  add({Severity::Warning, loc, std::move(message)});
}
void Diagnostics::note(SourceLoc loc, std::string message) {
  add({Severity::Note, loc, std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.list_) add(d);
}

std::string Diagnostics::format_one(const Diagnostic& d, const SourceManager* sources,
                                    bool caret_line) {
  static const char* const kNames[] = {"note", "warning", "error"};
  std::string out;
  const SourceFile* file = nullptr;
  if (sources && d.loc.valid() && d.loc.file < sources->size()) file = &sources->file(d.loc.file);
  if (file) {
    out += file->path + ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col) + ": ";
  } else {
    out += "fx9: ";
  }
  out += kNames[int(d.severity)];
  out += ": " + d.message + "\n";
  if (file && caret_line) {
    std::string_view text = file->line(d.loc.line);
    if (!text.empty()) {
      out += "    ";
      out += text;
      out += "\n    ";
      // Keep tabs so the caret lines up under the same glyph.
      for (uint32_t i = 1; i < d.loc.col && i <= text.size(); ++i)
        out += text[i - 1] == '\t' ? '\t' : ' ';
      out += "^\n";
    }
  }
  return out;
}

std::string Diagnostics::format(const SourceManager* sources, bool caret_lines) const {
  std::string out;
  for (const Diagnostic& d : list_) out += format_one(d, sources, caret_lines);
  return out;
}

}  // namespace fx
