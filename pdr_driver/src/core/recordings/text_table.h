// Text helpers shared by the recording readers (private to pdr_driver_core): field splitting,
// number parsing, and the data rows of a table read by column name, with every error naming the
// file, the line and the column.
#pragma once

#include <istream>
#include <map>
#include <string>
#include <vector>

#include "pdr_driver/recording_readers.h"

namespace pdr_driver {
namespace text {

std::string lower(std::string s);
std::string trim(const std::string& s);

// The fields of a line: comma-separated and trimmed (a field may be quoted, "Time (s)", with ""
// for a quote inside, as spreadsheet and phone-app exports write them) when `comma`, else
// separated by white space.
std::vector<std::string> split(const std::string& line, bool comma);

// A whole field as a finite double, in the syntax of pdr_driver/decimal_number.h (not "1.",
// hexadecimal, inf or nan, which std::strtod takes).
bool toDouble(const std::string& s, double& v);

// "<path>:<line>: ", the prefix of an error about that line.
std::string where(const std::string& path, std::size_t line);

// Appended to an error on a last line that has no line end.
constexpr const char* kCutShortNote =
    " (the last line, without a line end: is the file cut short?)";

// "" when `in` has opened `path` for reading; else "<path>: cannot open (<reason>)", errno's
// reason, or "<path>: is a folder, not a file" (a folder opens as an empty stream, which would
// read as an empty file).
std::string openError(const std::string& path, const std::istream& in);

// The line without a leading UTF-8 byte-order mark (the start of a spreadsheet's "CSV UTF-8"
// export; not part of the first column's name).
std::string withoutBom(const std::string& line);

// The data rows of a table below its header: blank lines are counted and skipped, every row
// must have the header's width, and fields are read by column name. Every error names the
// file, the line and the column, and is left in the ReadResult; an error on a last line without
// a line end says so (a file cut in its last number: "1e", "-", "1." are refused; a cut that
// leaves a well-formed number, "0.12" of "0.123456", cannot be seen).
class DataRows {
 public:
  DataRows(std::istream& in, const std::string& path, const std::vector<std::string>& header,
           const std::map<std::string, std::size_t>& columns, bool comma, ReadResult& result)
      : in_(in), path_(path), header_(header), columns_(columns), comma_(comma), r_(result) {}

  // The next row; false at the end of the file or on a row of the wrong width (r.error set).
  bool next();

  const std::string& field(const std::string& column) const { return fields_[columns_.at(column)]; }

  // The column as a finite number; false with r.error set otherwise.
  bool get(const std::string& column, double& v);

  bool getVector(const char* x, const char* y, const char* z, Eigen::Vector3d& v) {
    return get(x, v.x()) && get(y, v.y()) && get(z, v.z());
  }

  // Sets r.error about the current line; returns false.
  bool fail(const std::string& message);

 private:
  std::istream& in_;
  const std::string& path_;
  const std::vector<std::string>& header_;
  const std::map<std::string, std::size_t>& columns_;
  const bool comma_;
  ReadResult& r_;
  std::vector<std::string> fields_;
  bool unterminated_ = false;  // the current line ended at the end of the file
};

}  // namespace text
}  // namespace pdr_driver
