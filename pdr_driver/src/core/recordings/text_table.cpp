#include "recordings/text_table.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "pdr_driver/decimal_number.h"
#include "pdr_driver/printable_text.h"

namespace pdr_driver {
namespace text {
namespace {

// Comma-separated fields, each trimmed; a field may be quoted ("Time (s)", with "" for a quote
// inside), as spreadsheet and phone-app exports write them.
std::vector<std::string> splitComma(const std::string& line) {
  std::vector<std::string> out;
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
    } else if (c == '"' && trim(cur).empty()) {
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
  out.push_back(was_quoted ? cur : trim(cur));
  return out;
}

}  // namespace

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

std::vector<std::string> split(const std::string& line, bool comma) {
  std::vector<std::string> out;
  if (comma) {
    out = splitComma(line);
  } else {
    std::istringstream in(line);
    std::string cur;
    while (in >> cur) out.push_back(cur);
  }
  return out;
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

bool DataRows::next() {
  std::string line;
  while (std::getline(in_, line)) {
    ++r_.lines;
    // getline stopped at the end of the file, not at a line end.
    unterminated_ = in_.eof();
    const std::string t = trim(line);
    if (t.empty()) {
      ++r_.blank_lines;
      continue;
    }
    fields_ = split(t, comma_);
    if (fields_.size() == header_.size()) return true;
    return fail("expected " + std::to_string(header_.size()) + " fields as in the header, got " +
                std::to_string(fields_.size()));
  }
  return false;
}

bool DataRows::get(const std::string& column, double& v) {
  const std::size_t i = columns_.at(column);
  if (toDouble(fields_[i], v)) return true;
  return fail("column " + printable(header_[i], kQuotedBytes) + ": '" +
              printable(fields_[i], kQuotedBytes) + "' is not a finite number");
}

bool DataRows::fail(const std::string& message) {
  r_.error = where(path_, r_.lines) + message + (unterminated_ ? kCutShortNote : "");
  return false;
}

}  // namespace text
}  // namespace pdr_driver
