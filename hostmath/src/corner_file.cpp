#include "hostmath/corner_file.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "fx9/atomic_file.h"

namespace hostmath {

Result<CornerFile> parse_corner_file(const std::string& text, const std::string& path) {
  CornerFile out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false, have_board = false, have_size = false;
  size_t wanted = 0;
  auto fail = [&](const std::string& message) {
    return Error{path + ":" + std::to_string(number) + ": error: " + message};
  };
  while (std::getline(in, line)) {
    ++number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    std::string rest;
    auto no_more = [&] { return !(words >> rest); };
    if (!header) {
      int version = 0;
      if (key != "fx9-corners" || !(words >> version) || !no_more())
        return fail("expected 'fx9-corners 1' as the first line");
      if (version != 1) return fail("unsupported corner file version " + std::to_string(version));
      header = true;
    } else if (key == "board") {
      if (!(words >> out.board.columns >> out.board.rows >> out.square_size) || !no_more() ||
          out.board.columns < 2 || out.board.rows < 2 || out.board.columns * out.board.rows > 100000 ||
          !(out.square_size > 0) || !std::isfinite(out.square_size))
        return fail("expected 'board COLUMNS ROWS SQUARE' (at least 2x2 corners, square > 0)");
      wanted = size_t(out.board.columns * out.board.rows);
      have_board = true;
    } else if (key == "image-size") {
      if (!(words >> out.size.width >> out.size.height) || !no_more() || out.size.width <= 0 ||
          out.size.height <= 0 || out.size.width > 1 << 16 || out.size.height > 1 << 16)
        return fail("expected 'image-size WIDTH HEIGHT' (positive)");
      have_size = true;
    } else if (key == "view") {
      if (!have_board || !have_size) return fail("'view' before 'board' and 'image-size'");
      if (!out.first.empty() && out.first.back().size() != wanted)
        return fail("the previous view has " + std::to_string(out.first.back().size()) +
                    " corners, the board " + std::to_string(wanted));
      std::string a, b;
      if (!(words >> a >> b) || !no_more()) return fail("expected 'view NAME1 NAME2'");
      out.names1.push_back(a);
      out.names2.push_back(b);
      out.first.emplace_back();
      out.second.emplace_back();
    } else {
      if (out.first.empty()) return fail("unknown keyword '" + key + "'");
      std::istringstream numbers(line);
      double v[4];
      for (double& x : v) {
        std::string word;
        char* end = nullptr;
        if (!(numbers >> word)) return fail("expected four numbers: x1 y1 x2 y2");
        x = std::strtod(word.c_str(), &end);
        if (*end != '\0' || !std::isfinite(x)) return fail("'" + word + "' is not a finite number");
      }
      if (numbers >> rest) return fail("expected four numbers: x1 y1 x2 y2");
      if (out.first.back().size() == wanted)
        return fail("more corners than the board's " + std::to_string(wanted));
      out.first.back().emplace_back(v[0], v[1]);
      out.second.back().emplace_back(v[2], v[3]);
    }
  }
  ++number;
  if (!header) return fail("empty corner file (expected 'fx9-corners 1')");
  if (out.first.empty()) return fail("no views");
  if (out.first.back().size() != wanted)
    return fail("the last view has " + std::to_string(out.first.back().size()) +
                " corners, the board " + std::to_string(wanted));
  return out;
}

Result<CornerFile> read_corner_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": error: cannot open the file"};
  std::ostringstream s;
  s << in.rdbuf();
  return parse_corner_file(s.str(), path);
}

std::string format_corner_file(const CornerFile& c) {
  std::ostringstream s;
  s << "fx9-corners 1\n"
    << "board " << c.board.columns << " " << c.board.rows << " " << c.square_size << "\n"
    << "image-size " << c.size.width << " " << c.size.height << "\n"
    << std::fixed << std::setprecision(4);
  for (size_t v = 0; v < c.first.size(); ++v) {
    s << "view " << c.names1[v] << " " << c.names2[v] << "\n";
    for (size_t i = 0; i < c.first[v].size(); ++i)
      s << c.first[v][i].x() << " " << c.first[v][i].y() << " " << c.second[v][i].x() << " "
        << c.second[v][i].y() << "\n";
  }
  return s.str();
}

std::string write_corner_file(const std::string& path, const CornerFile& corners) {
  if (!fx9::write_file_atomically(path, format_corner_file(corners)))
    return path + ": error: cannot write the file";
  return "";
}

}  // namespace hostmath
