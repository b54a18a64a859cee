#include "frame_sequence.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <system_error>

namespace fx9_tools {

namespace fs = std::filesystem;

namespace {

bool all_digits(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A printf pattern with one integer conversion (%d, %4d, %04d; %% is a literal percent).
struct NumberPattern {
  fs::path folder;
  std::string prefix, suffix;  // of the file name around the number
  std::string conversion;      // "%04d"
  bool valid = false;
  std::string format(long n) const {
    char digits[32];
    std::snprintf(digits, sizeof digits, conversion.c_str(), n);
    return (folder / (prefix + digits + suffix)).string();
  }
};

std::string unescape_percent(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') ++i;
  }
  return out;
}

// "" when `path` is no pattern; otherwise fills `p` or says what is wrong with it.
std::string parse_pattern(const std::string& path, NumberPattern& p) {
  fs::path f(path);
  std::string name = f.filename().string();
  size_t at = std::string::npos;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') continue;
    if (i + 1 < name.size() && name[i + 1] == '%') {
      ++i;
      continue;
    }
    if (at != std::string::npos) return "'" + path + "': a pattern takes one %d";
    at = i;
  }
  if (at == std::string::npos) {
    if (f.parent_path().string().find('%') != std::string::npos)
      return "'" + path + "': the frame number goes in the file name, not the folder";
    return "";
  }
  size_t i = at + 1;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i >= name.size() || name[i] != 'd' || i - at > 4)
    return "'" + path + "': the pattern's conversion must be %d or %0Nd";
  p.folder = f.parent_path().empty() ? fs::path(".") : f.parent_path();
  p.prefix = unescape_percent(name.substr(0, at));
  p.suffix = unescape_percent(name.substr(i + 1));
  p.conversion = name.substr(at, i + 1 - at);
  p.valid = true;
  return "";
}

// Every frame number the pattern's folder holds a file for.
std::string numbered_files(const NumberPattern& p, std::map<long, std::string>& out) {
  std::error_code ec;
  fs::directory_iterator it(p.folder, ec), end;
  if (ec) return p.folder.string() + ": cannot list the folder: " + ec.message();
  for (; it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name.size() <= p.prefix.size() + p.suffix.size() || name.rfind(p.prefix, 0) != 0 ||
        name.compare(name.size() - p.suffix.size(), p.suffix.size(), p.suffix) != 0)
      continue;
    std::string digits =
        name.substr(p.prefix.size(), name.size() - p.prefix.size() - p.suffix.size());
    if (digits.size() > 9 || !all_digits(digits)) continue;
    long n = std::stol(digits);
    if (p.format(n) == it->path().string()) out[n] = it->path().string();  // same spelling
  }
  return ec ? p.folder.string() + ": " + ec.message() : "";
}

bool is_image_name(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".ppm" ||
         ext == ".pfm";
}

std::string folder_images(const std::string& folder, std::vector<std::string>& out) {
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file() && is_image_name(it->path())) out.push_back(it->path().string());
  if (ec) return folder + ": cannot list the folder: " + ec.message();
  std::sort(out.begin(), out.end());
  if (out.empty()) return folder + ": no images (.png .jpg .pgm .ppm .pfm) in the folder";
  return "";
}

std::string from_patterns(const NumberPattern& l, const NumberPattern& r, FrameList& out) {
  std::map<long, std::string> left, right;
  for (auto [p, files] : {std::pair{&l, &left}, std::pair{&r, &right}}) {
    std::string e = numbered_files(*p, *files);
    if (!e.empty()) return e;
  }
  if (left.empty()) return "'" + l.format(0) + "' ...: no file matches the pattern";
  if (right.empty()) return "'" + r.format(0) + "' ...: no file matches the pattern";
  long first = std::min(left.begin()->first, right.begin()->first);
  long last = std::max(left.rbegin()->first, right.rbegin()->first);
  for (long n = first; n <= last; ++n) {
    bool has_left = left.count(n), has_right = right.count(n);
    if (!has_left || !has_right)
      return "the sequence misses frame " + std::to_string(n) + ": no " +
             (has_left ? r.format(n) : l.format(n)) + " (frames " + std::to_string(first) + ".." +
             std::to_string(last) + ")";
    out.frames.push_back({left[n], right[n], n});
  }
  return "";
}

}  // namespace

std::string list_stereo_frames(const std::string& left, const std::string& right, FrameList& out) {
  out = {};
  NumberPattern lp, rp;
  for (auto [path, p] : {std::pair{&left, &lp}, std::pair{&right, &rp}}) {
    std::string e = parse_pattern(*path, *p);
    if (!e.empty()) return e;
  }
  if (lp.valid != rp.valid) return "LEFT and RIGHT must both be numbered patterns (%d) or neither";
  if (lp.valid) {
    out.sequence = true;
    return from_patterns(lp, rp, out);
  }
  std::error_code ec;
  bool left_dir = fs::is_directory(left, ec), right_dir = fs::is_directory(right, ec);
  if (left_dir != right_dir) return "LEFT and RIGHT must both be folders or both be images";
  if (!left_dir) {
    for (const std::string* p : {&left, &right})
      if (!fs::is_regular_file(*p, ec)) return *p + ": no such image";
    out.frames.push_back({left, right, 0});
    return "";
  }
  out.sequence = true;
  std::vector<std::string> l, r;
  for (auto [folder, files] : {std::pair{&left, &l}, std::pair{&right, &r}}) {
    std::string e = folder_images(*folder, *files);
    if (!e.empty()) return e;
  }
  if (l.size() != r.size())
    return "the folders hold different numbers of images: " + left + " " +
           std::to_string(l.size()) + ", " + right + " " + std::to_string(r.size());
  for (size_t i = 0; i < l.size(); ++i) out.frames.push_back({l[i], r[i], long(i)});
  return "";
}

std::string parse_frame_range(const std::string& text, FrameRange& range) {
  auto number = [](const std::string& s, size_t& v) {
    if (s.empty() || s.size() > 12 || !all_digits(s)) return false;
    v = std::stoull(s);
    return true;
  };
  std::string why =
      "--frames takes START:END (END excluded, either may be left out) or N, got '" + text + "'";
  size_t colon = text.find(':');
  FrameRange r;
  if (colon == std::string::npos) {
    if (!number(text, r.start)) return why;
    r.end = r.start + 1;
  } else {
    std::string a = text.substr(0, colon), b = text.substr(colon + 1);
    if ((!a.empty() && !number(a, r.start)) || (!b.empty() && !number(b, r.end))) return why;
    if (r.end <= r.start) return "--frames " + text + ": END must be greater than START";
  }
  range = r;
  return "";
}

}  // namespace fx9_tools
