#include "opencv_yaml.h"

#include <yaml.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace hostmath {

namespace {

std::string at_line(const std::string& path, const yaml_node_t* node) {
  return path + ":" + std::to_string(node ? node->start_mark.line + 1 : 1) + ": error: ";
}

std::string scalar_text(const yaml_node_t* n) {
  return n && n->type == YAML_SCALAR_NODE
             ? std::string(reinterpret_cast<const char*>(n->data.scalar.value),
                           n->data.scalar.length)
             : std::string();
}

bool to_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(v);
}

struct Document {
  yaml_document_t doc;
  bool loaded = false;
  ~Document() {
    if (loaded) yaml_document_delete(&doc);
  }
  yaml_node_t* node(int index) { return yaml_document_get_node(&doc, index); }
};

Result<Eigen::MatrixXd> read_matrix(const std::string& path, Document& d, const std::string& name,
                                    yaml_node_t* node) {
  if (node->type != YAML_MAPPING_NODE)
    return Error{at_line(path, node) + "matrix '" + name +
                 "' must be a mapping of rows, cols, dt, data"};
  yaml_node_t *rows_n = nullptr, *cols_n = nullptr, *dt_n = nullptr, *data_n = nullptr;
  for (yaml_node_pair_t* p = node->data.mapping.pairs.start; p < node->data.mapping.pairs.top;
       ++p) {
    std::string key = scalar_text(d.node(p->key));
    yaml_node_t* value = d.node(p->value);
    if (key == "rows")
      rows_n = value;
    else if (key == "cols")
      cols_n = value;
    else if (key == "dt")
      dt_n = value;
    else if (key == "data")
      data_n = value;
  }
  double rows = 0, cols = 0;
  if (!to_number(scalar_text(rows_n), rows) || !to_number(scalar_text(cols_n), cols) || rows < 1 ||
      cols < 1 || rows > 10000 || cols > 10000 || rows != std::floor(rows) ||
      cols != std::floor(cols))
    return Error{at_line(path, node) + "matrix '" + name + "' needs positive rows and cols"};
  std::string dt = scalar_text(dt_n);
  if (!is_opencv_scalar_type(dt))
    return Error{at_line(path, dt_n ? dt_n : node) + "matrix '" + name +
                 "' has unsupported element type '" + dt + "' (one channel: d f i u s w c)"};
  if (!data_n || data_n->type != YAML_SEQUENCE_NODE)
    return Error{at_line(path, data_n ? data_n : node) + "matrix '" + name +
                 "' needs a data: [ ... ] list"};
  const long count = data_n->data.sequence.items.top - data_n->data.sequence.items.start;
  const long n_rows = long(rows), n_cols = long(cols), expected = n_rows * n_cols;
  if (count != expected)
    return Error{at_line(path, data_n) + "matrix '" + name + "' has " + std::to_string(count) +
                 " values, " + std::to_string(expected) + " expected"};
  Eigen::MatrixXd m(n_rows, n_cols);
  for (long i = 0; i < count; ++i) {
    yaml_node_t* item = d.node(data_n->data.sequence.items.start[i]);
    double v;
    if (!to_number(scalar_text(item), v))
      return Error{at_line(path, item) + "matrix '" + name + "': '" + scalar_text(item) +
                   "' is not a finite number"};
    m(i / n_cols, i % n_cols) = v;  // row-major, as OpenCV writes
  }
  return m;
}

}  // namespace

bool is_opencv_scalar_type(const std::string& dt) {
  return dt.size() == 1 && std::strchr("dfiuswc", dt[0]);
}

Result<StorageEntries> parse_opencv_yaml(const std::string& path, std::string text) {
  // OpenCV's "%YAML:1.0" is not a directive libyaml (or YAML) knows; the line is blanked so the
  // line numbers stay the file's.
  if (text.rfind("%YAML", 0) == 0) {
    size_t eol = text.find('\n');
    text.replace(0, eol == std::string::npos ? text.size() : eol, "");
  }
  yaml_parser_t parser;
  if (!yaml_parser_initialize(&parser))
    return Error{path + ": error: cannot start the YAML parser"};
  std::unique_ptr<yaml_parser_t, void (*)(yaml_parser_t*)> guard(&parser, yaml_parser_delete);
  yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                               text.size());
  Document d;
  if (!yaml_parser_load(&parser, &d.doc))
    return Error{path + ":" + std::to_string(parser.problem_mark.line + 1) +
                 ": error: " + (parser.problem ? parser.problem : "malformed YAML")};
  d.loaded = true;
  yaml_node_t* root = yaml_document_get_root_node(&d.doc);
  if (!root || root->type != YAML_MAPPING_NODE)
    return Error{path + ":1: error: not an OpenCV FileStorage file (no top-level mapping)"};
  StorageEntries out;
  for (yaml_node_pair_t* p = root->data.mapping.pairs.start; p < root->data.mapping.pairs.top;
       ++p) {
    std::string name = scalar_text(d.node(p->key));
    yaml_node_t* value = d.node(p->value);
    if (name.empty() || !value) continue;
    const char* tag = reinterpret_cast<const char*>(value->tag);
    if (tag && std::strstr(tag, "opencv-matrix")) {
      auto m = read_matrix(path, d, name, value);
      if (!m) return Error{m.error()};
      out[name] = *m;
    } else if (double v; value->type == YAML_SCALAR_NODE && to_number(scalar_text(value), v)) {
      out[name] = Eigen::MatrixXd::Constant(1, 1, v);
    }
    // Strings, sequences and nested maps are not calibration data: ignored, as in the XML form.
  }
  return out;
}

}  // namespace hostmath
