#include "pdr_driver/text_table.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"

namespace pdr_driver {
namespace text {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool toDouble(const std::string& s, double& v) {
  if (!isDecimalNumber(s)) return false;
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE && std::isfinite(v);
}

std::string where(const std::string& path, std::size_t line) {
  return path + ":" + std::to_string(line) + ": ";
}

std::string openError(const std::string& path, const std::istream& in) {
  if (!in) return path + ": cannot open (" + std::string(std::strerror(errno)) + ")";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path + ": is a folder, not a file";
  return "";
}

std::string withoutBom(const std::string& line) {
  return line.rfind("\xEF\xBB\xBF", 0) == 0 ? line.substr(3) : line;
}

}  // namespace text

using Wording = TableFormat::Wording;
using text::trim;

TableFormat TableFormat::plainCsv(Wording wording) {
  TableFormat f;
  f.separator = Separator::kComma;
  f.quotes = false;
  f.trailing_separator_ends_row = true;
  f.case_sensitive = true;
  f.wording = wording;
  return f;
}

std::vector<std::string> splitCells(const std::string& line, const TableFormat& f) {
  std::vector<std::string> out;
  if (f.separator == TableFormat::Separator::kWhiteSpace) {
    std::istringstream in(line);
    for (std::string cell; in >> cell;) out.push_back(cell);
    return out;
  }
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (f.quotes && c == '"' && trim(cur).empty()) {
      quoted = was_quoted = true;
      cur.clear();
    } else if (c == ',') {
      out.push_back(was_quoted ? cur : trim(cur));
      cur.clear();
      was_quoted = false;
    } else if (!was_quoted || (c != ' ' && c != '\t' && c != '\r')) {
      cur += c;
    }
  }
  // std::getline's split has no cell after a separator that ends the line (nor in an empty one),
  // white space after it aside: "1,2,\r" is "1,2," with a CRLF line end.
  const std::size_t last = line.find_last_not_of(" \t\r");
  if (!f.trailing_separator_ends_row || quoted || !(last == std::string::npos || line[last] == ','))
    out.push_back(was_quoted ? cur : trim(cur));
  return out;
}

bool TextTable::nextLine(std::string& line, bool any) {
  while (std::getline(in_, line)) {
    // getline stopped at the end of the file, not at a line end.
    unterminated_ = in_.eof();
    if (++lines_ == 1) line = text::withoutBom(line);
    if (any) return true;
    const std::string text = trim(line);
    if (format_.comment_lines && text.rfind('#', 0) == 0) continue;
    if (!text.empty()) return true;
    ++blank_lines_;
  }
  return false;
}

bool TextTable::readHeader(const std::string& no_header) {
  std::string line;
  if (!nextLine(line, format_.header_on_first_line)) {
    error_ = no_header;
    return false;
  }
  if (format_.separator == TableFormat::Separator::kDetect)
    format_.separator = line.find(',') != std::string::npos ? TableFormat::Separator::kComma
                                                            : TableFormat::Separator::kWhiteSpace;
  std::vector<std::string> cells = splitCells(line, format_);
  double first = 0.0;
  if (format_.header_optional && !cells.empty() && text::toDouble(cells[0], first)) {
    cells_ = std::move(cells);
    row_pending_ = true;
    return true;
  }
  return setHeader(std::move(cells));
}

bool TextTable::setHeader(std::vector<std::string> names) {
  if (format_.separator == TableFormat::Separator::kDetect)
    format_.separator = TableFormat::Separator::kComma;
  header_ = std::move(names);
  columns_.clear();
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (!columns_.emplace(format_.case_sensitive ? header_[i] : text::lower(header_[i]), i)
             .second) {
      error_ = at() + (format_.wording == Wording::kSteps ? "header: " : "") + "column '" +
               printable(header_[i], kQuotedBytes) + "' appears twice";
      return false;
    }
  }
  return true;
}

std::size_t TextTable::find(const std::string& name) const {
  const auto it = columns_.find(format_.case_sensitive ? name : text::lower(name));
  return it == columns_.end() ? std::string::npos : it->second;
}

std::size_t TextTable::lookup(const std::string& key) const {
  if (!keyed_) return find(key);
  const auto it = keys_.find(key);
  return it == keys_.end() ? std::string::npos : it->second;
}

bool TextTable::require(const std::vector<std::string>& keys, const std::string& note) {
  for (const std::string& name : keys) {
    if (has(name)) continue;
    const std::string quoted = "'" + name + "'";
    error_ = at() +
             (format_.wording == Wording::kRecording ? "header has no column " + quoted
              : format_.wording == Wording::kHarness ? "missing column " + quoted
                                                     : "header: column " + quoted + " missing") +
             (note.empty() ? "" : " (" + note + ")");
    return false;
  }
  return true;
}

bool TextTable::next() {
  std::string line;
  if (row_pending_)
    row_pending_ = false;
  else if (nextLine(line, false))
    cells_ = splitCells(line, format_);
  else
    return false;
  if (!format_.same_width || cells_.size() == header_.size()) return true;
  const std::string width = std::to_string(header_.size()), got = std::to_string(cells_.size());
  return fail(format_.wording == Wording::kHarness
                  ? got + " values, the header has " + width + " columns"
                  : "expected " + width + " fields as in the header, got " + got);
}

std::size_t TextTable::index(const std::string& key) const {
  const std::size_t i = lookup(key);
  if (i >= header_.size())
    throw std::out_of_range(path_ + ": the table has no column '" + key + "' to read");
  return i;
}

const std::string& TextTable::cell(const std::string& key) const {
  static const std::string kAbsent;
  const std::size_t i = index(key);
  return i < cells_.size() ? cells_[i] : kAbsent;
}

bool TextTable::number(const std::string& key, double& v) {
  const std::size_t i = index(key);
  if (i >= cells_.size()) return setError(atColumn(i) + "missing value");
  if (text::toDouble(cells_[i], v)) return true;
  const std::string quoted = "'" + printable(cells_[i], kQuotedBytes) + "'";
  return setError(atColumn(i) + (format_.wording == Wording::kSteps
                                     ? "expected a finite number, got " + quoted
                                     : quoted + " is not a finite number"));
}

std::string TextTable::at() const {
  return format_.wording == Wording::kHarness ? path_ + ": line " + std::to_string(lines_) + ": "
                                              : text::where(path_, lines_);
}

std::string TextTable::atColumn(std::size_t i) const {
  const std::string name = printable(header_[i], kQuotedBytes);
  if (format_.wording == Wording::kHarness)
    return path_ + ": line " + std::to_string(lines_) + ", column '" + name + "': ";
  return at() + "column " + (format_.wording == Wording::kRecording ? name : "'" + name + "'") +
         ": ";
}

bool TextTable::fail(const std::string& message) { return setError(at() + message); }

bool TextTable::setError(const std::string& error) {
  error_ = error + (unterminated_ ? text::kCutShortNote : "");
  return false;
}

}  // namespace pdr_driver
