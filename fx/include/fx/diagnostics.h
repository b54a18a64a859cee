// Source files, locations and user-facing diagnostics.
//
// Every error fx9 reports about an effect file is a Diagnostic: a severity, the location in the
// user's own file (after #include and macro expansion are undone), and a message that says what
// was found and what was expected. Internal bugs are asserts, never diagnostics.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// Source bytes as fxc reads them, as UTF-8 with LF or CRLF line ends: a UTF-8 byte-order mark is
// dropped, UTF-16 LE/BE (with a byte-order mark, or ASCII text without one) is converted, and a
// lone CR ends a line.
std::string decode_source_text(std::string text);

// One file as read from disk (or memory), decoded by decode_source_text. Immutable once loaded.
struct SourceFile {
  std::string path;  // as the user named it, or as resolved through #include
  std::string text;
  std::vector<uint32_t> line_starts;  // byte offset of each line's first character

  SourceFile(std::string p, std::string t);
  std::string_view line(uint32_t line_number) const;  // 1-based, without the newline
};

// 1-based line and column in a SourceFile; file == kNoFile for generated code without origin.
struct SourceLoc {
  static constexpr uint32_t kNoFile = 0xffffffffu;
  uint32_t file = kNoFile;
  uint32_t line = 0;
  uint32_t col = 0;
  bool valid() const { return file != kNoFile; }
  bool operator==(const SourceLoc&) const = default;
};

// Owns every file an effect pulls in, so SourceLocs stay valid as long as the manager lives.
class SourceManager {
 public:
  uint32_t add(std::string path, std::string text);
  const SourceFile& file(uint32_t id) const { return *files_.at(id); }
  size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
};

enum class Severity { Note, Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
};

// An ordered collection of diagnostics with one output format:
//   path:line:col: error: message
//       source line
//       ^
class Diagnostics {
 public:
  void error(SourceLoc loc, std::string message);
  void warning(SourceLoc loc, std::string message);
  void note(SourceLoc loc, std::string message);
  void add(Diagnostic d) {
    if (d.severity == Severity::Error) ++error_count_;
    list_.push_back(std::move(d));
  }
  void append(const Diagnostics& other);

  bool has_errors() const { return error_count_ > 0; }
  size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& list() const { return list_; }
  bool empty() const { return list_.empty(); }

  // Formats all diagnostics; `sources` may be null (then no caret lines and no paths).
  std::string format(const SourceManager* sources, bool caret_lines = true) const;
  static std::string format_one(const Diagnostic& d, const SourceManager* sources, bool caret_line);

 private:
  std::vector<Diagnostic> list_;
  size_t error_count_ = 0;
};

}  // namespace fx
