#include "engine/core/csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"

namespace ped::csv {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r')) --b;
  std::string t = s.substr(a, b - a);
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') t = t.substr(1, t.size() - 2);
  return t;
}

// Splits a line and records the 1-based column where each cell starts.
std::vector<std::string> split(const std::string& line, char sep, std::vector<int>* starts) {
  std::vector<std::string> cells;
  std::string cur;
  bool quoted = false;
  int start = 1;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') quoted = !quoted;
    if (c == sep && !quoted) {
      cells.push_back(trim(cur));
      if (starts) starts->push_back(start);
      cur.clear();
      start = static_cast<int>(i) + 2;
    } else {
      cur += c;
    }
  }
  cells.push_back(trim(cur));
  if (starts) starts->push_back(start);
  return cells;
}

char detect_separator(const std::string& header) {
  const auto n_comma = std::count(header.begin(), header.end(), ',');
  const auto n_semi = std::count(header.begin(), header.end(), ';');
  const auto n_tab = std::count(header.begin(), header.end(), '\t');
  if (n_tab > n_comma && n_tab > n_semi) return '\t';
  if (n_semi > n_comma) return ';';
  return ',';
}

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
}

}  // namespace

std::size_t Table::index(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return j;
  std::string avail;
  for (std::size_t j = 0; j < names.size(); ++j) avail += (j ? ", " : "") + names[j];
  throw InputError(fmt::format("{}: no column '{}' (the columns are: {})", source, name, avail));
}

bool Table::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

Table parse(const std::string& text, const std::string& name) {
  Table t;
  t.source = name;
  std::stringstream in(text);
  std::string line;
  int lineno = 0;
  bool have_header = false;
  char sep = ',';
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1 && line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF &&
        static_cast<unsigned char>(line[1]) == 0xBB && static_cast<unsigned char>(line[2]) == 0xBF)
      line = line.substr(3);
    if (blank(line)) continue;
    // Comment lines: '#' (most tools) and '$' (LS-DYNA ASCII output).
    const bool comment = line[0] == '#' || line[0] == '$';
    if (!have_header) {
      if (comment) continue;
      sep = detect_separator(line);
      t.names = split(line, sep, nullptr);
      for (std::size_t j = 0; j < t.names.size(); ++j) {
        if (t.names[j].empty())
          throw InputError(fmt::format("{}:{}: header: column {} has no name", name, lineno, j + 1));
        for (std::size_t k = 0; k < j; ++k)
          if (t.names[k] == t.names[j])
            throw InputError(fmt::format("{}:{}: header: column name '{}' appears twice", name, lineno, t.names[j]));
      }
      t.cols.assign(t.names.size(), {});
      have_header = true;
      continue;
    }
    if (comment) continue;
    std::vector<int> starts;
    const auto cells = split(line, sep, &starts);
    if (cells.size() != t.names.size())
      throw InputError(fmt::format("{}:{}: expected {} cells as in the header, found {}", name, lineno,
                                   t.names.size(), cells.size()));
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const std::string& c = cells[j];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end == c.c_str() || *end != '\0' || errno == ERANGE)
        throw InputError(fmt::format("{}:{}:{}: column '{}': expected a number, found '{}'", name, lineno, starts[j],
                                     t.names[j], c));
      t.cols[j].push_back(v);
    }
  }
  if (!have_header) throw InputError(fmt::format("{}: the file has no header line (expected column names)", name));
  return t;
}

Table read(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(fmt::format("{}: cannot open the file (does it exist and is it readable?)", path));
  std::string text;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  return parse(text, path);
}

// ---- writing -------------------------------------------------------------------------------------------

namespace {

std::string header_line(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t j = 0; j < names.size(); ++j) s += (j ? "," : "") + names[j];
  return s + "\n";
}

void append_row(std::string& s, const double* v, std::size_t n) {
  char buf[64];
  for (std::size_t j = 0; j < n; ++j) {
    if (j) s += ',';
    // printf's %.10g (std::to_chars with a precision is specified as printf; about 3x faster than fmt's "{:.10g}")
    const auto r = std::to_chars(buf, buf + sizeof buf, v[j], std::chars_format::general, 10);
    s.append(buf, r.ptr);
  }
  s += '\n';
}

}  // namespace

Writer::Writer(const std::string& path, std::vector<std::string> names, std::size_t flush_every)
    : path_(path), names_(std::move(names)), flush_every_(std::max<std::size_t>(1, flush_every)) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(fmt::format("{}: cannot create the file", path));
  out_ << header_line(names_);
  out_.flush();
}

Writer::~Writer() {
  if (out_.is_open()) out_.close();
}

void Writer::row(const std::vector<double>& values) {
  if (values.size() != names_.size())
    throw InputError(fmt::format("{}: a row of {} values for {} columns", path_, values.size(), names_.size()));
  std::string s;
  append_row(s, values.data(), values.size());
  out_ << s;
  if (++since_flush_ >= flush_every_) {
    out_.flush();
    since_flush_ = 0;
  }
}

void Writer::close() {
  if (out_.is_open()) {
    out_.flush();
    out_.close();
  }
}

void write(const std::string& path, const std::vector<std::string>& names,
           const std::vector<std::vector<double>>& cols) {
  if (cols.size() != names.size())
    throw InputError(fmt::format("{}: {} columns of data for {} names", path, cols.size(), names.size()));
  const std::size_t n = cols.empty() ? 0 : cols.front().size();
  for (std::size_t j = 0; j < cols.size(); ++j)
    if (cols[j].size() != n)
      throw InputError(fmt::format("{}: column '{}' has {} rows, expected {}", path, names[j], cols[j].size(), n));
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot create the file", tmp));
    out << header_line(names);
    std::string s;
    std::vector<double> row(cols.size());
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < cols.size(); ++j) row[j] = cols[j][i];
      append_row(s, row.data(), row.size());
      if (s.size() > (1u << 20)) {
        out << s;
        s.clear();
      }
    }
    out << s;
    if (!out.flush()) throw InputError(fmt::format("{}: write failed (disk full?)", tmp));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace ped::csv
