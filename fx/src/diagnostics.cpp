#include "fx/diagnostics.h"

namespace fx {

SourceFile::SourceFile(std::string p, std::string t) : path(std::move(p)), text(std::move(t)) {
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
  ++error_count_;
}
void Diagnostics::warning(SourceLoc loc, std::string message) {
  add({Severity::Warning, loc, std::move(message)});
}
void Diagnostics::note(SourceLoc loc, std::string message) {
  add({Severity::Note, loc, std::move(message)});
}

void Diagnostics::append(const Diagnostics& other) {
  for (const Diagnostic& d : other.list_) {
    list_.push_back(d);
    if (d.severity == Severity::Error) ++error_count_;
  }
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
