// The suite's reader of headed text tables (a header line of column names, then rows of cells):
// the recording readers (CSV, Xsens, OxIOD, phone apps), pdr_localization's step, waypoint and
// errors CSVs, pdr_fuzzy's steps CSV. Columns by name, numbers in the syntax of
// pdr_driver/decimal_number.h, every error naming the file, the line and the column; where the
// readers differ, TableFormat says how. Also the text helpers of the line-based readers. No ROS.
#pragma once

#include <cstddef>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace pdr_driver {
namespace text {

std::string lower(std::string s);
// Without the leading and trailing " \t\r\n".
std::string trim(const std::string& s);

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

}  // namespace text

// How a table is written and how its errors are worded; the defaults are the recording readers'
// (a CSV export: comma- or space-separated, quoted cells, column names in any case). Common to
// all: a UTF-8 byte-order mark before the first line is read past, cells are trimmed of
// " \t\r" (so CRLF line ends read as LF ones), lines of white space only are skipped and
// counted (not the header when header_on_first_line), and a number is a whole cell in the
// syntax of decimal_number.h.
struct TableFormat {
  enum class Separator {
    kComma,
    kWhiteSpace,  // runs of white space (Xsens MT Manager's exports)
    kDetect,      // kComma when the header line has a comma, else kWhiteSpace
  };
  Separator separator = Separator::kDetect;
  // A cell may be quoted, "Time (s)", with "" for a quote inside (spreadsheet and phone-app
  // exports); else a quote is part of the cell.
  bool quotes = true;
  // A separator at the end of the line (white space after it aside, the CR of a CRLF line end)
  // ends the row: "1,2," is two cells, as std::getline splits; else it is followed by an empty
  // cell (three).
  bool trailing_separator_ends_row = false;
  // The header is the first line (the first after the caller's preamble), whatever it holds;
  // else the first that is not blank (nor a comment).
  bool header_on_first_line = false;
  // Lines whose first character other than white space is '#' are skipped (before the header
  // too).
  bool comment_lines = false;
  // The first line (as header_on_first_line says) is the header only when its first cell is not
  // a number: a recording whose header line may be left out. Else that line is the first row,
  // which next() returns first, and header() is empty until setHeader names the columns.
  bool header_optional = false;
  // Column names compared as written; else without regard to case ("AX" is ax), duplicates
  // too.
  bool case_sensitive = false;
  // Every row has the header's width (a decimal comma, "0,7", makes a row one wider); else a
  // wider row is read and a narrower one's absent cell is an error when read.
  bool same_width = true;

  // The wording of the errors, each reader's own (scripts and tests read them): "<path>:<line>:
  // column ax: '<cell>' is not a finite number", "... expected 4 fields as in the header, got
  // 3", "... header has no column 'ax'" (kRecording); "<path>: line <n>, column 'x': '<cell>' is
  // not a finite number", "<path>: line <n>: 3 values, the header has 4 columns", "... missing
  // column 'x'" (kHarness); "<path>:<line>: column 'x': expected a finite number, got
  // '<cell>'", "... header: column 'x' missing" (kSteps).
  enum class Wording { kRecording, kHarness, kSteps };
  Wording wording = Wording::kRecording;

  // A CSV as std::getline splits it: commas, a quote part of the cell, "1,2," two cells, names
  // as written (pdr_localization's and pdr_fuzzy's CSVs).
  static TableFormat plainCsv(Wording wording);
};

// The cells of one line as `format` splits them (Separator::kDetect taken as kComma).
std::vector<std::string> splitCells(const std::string& line, const TableFormat& format);

// A table read from `in` (opened by the caller, who words its own open errors): readHeader,
// then next() row by row, each cell read by column name. A function that fails returns false
// and leaves the error, naming the file and the line (and the column), in error(); an error on
// a last line without a line end says so (a file cut in its last number: "1e", "-", "1." are
// refused; a cut that leaves a well-formed number, "0.12" of "0.123456", cannot be seen).
class TextTable {
 public:
  // `lines_read`: the lines of `in` its caller has read before the table (a preamble).
  TextTable(std::istream& in, const std::string& path, const TableFormat& format,
            std::size_t lines_read = 0)
      : in_(in), path_(path), format_(format), lines_(lines_read) {}

  // Reads the header line (with format.header_optional, maybe the first row instead). False with
  // error() set: `no_header` (the caller's wording of a file without one; header() empty) or a
  // column name that appears twice (header() holds the line's names).
  bool readHeader(const std::string& no_header);
  // A table without a header line: its columns by position under `names`. False with error()
  // set when a name appears twice (as readHeader).
  bool setHeader(std::vector<std::string> names);

  const std::vector<std::string>& header() const { return header_; }
  // The header's column `name` (compared as format.case_sensitive says); npos when absent.
  std::size_t find(const std::string& name) const;
  // Whether the table has column `key`: a name given to setKeys once it was called, else a
  // header name.
  bool has(const std::string& key) const { return lookup(key) != std::string::npos; }
  // Whether the table has every one of `keys` (as has()); false with error() naming the first
  // absent one, followed by " (<note>)" when `note` is given.
  bool require(const std::vector<std::string>& keys, const std::string& note = "");
  // The names cell() and number() take from now on instead of the header's: the caller's own
  // names for the file's columns (a recording's ax for its "Acceleration x (m/s^2)").
  void setKeys(std::map<std::string, std::size_t> keys) {
    keys_ = std::move(keys);
    keyed_ = true;
  }

  // The next row: false at the end of the table, or on a row of the wrong width (error() set).
  bool next();
  // The current row's number of cells (another than the header's only when !format.same_width).
  std::size_t width() const { return cells_.size(); }
  // The current row's cell of column `key` (a header name, or one given to setKeys); "" for a
  // narrower row's absent cell when !format.same_width.
  const std::string& cell(const std::string& key) const;
  // The cell as a finite number; false with error() set otherwise.
  bool number(const std::string& key, double& v);
  // Columns x, y, z into v[0..2] (an Eigen vector's data()).
  bool numbers(const char* x, const char* y, const char* z, double* v) {
    return number(x, v[0]) && number(y, v[1]) && number(z, v[2]);
  }

  // "<path>:<line>: " (or "<path>: line <line>: " in the harness's wording): the prefix of an
  // error about the current line.
  std::string at() const;
  // Sets error() to at() + `message`, with kCutShortNote on a last line without a line end;
  // returns false.
  bool fail(const std::string& message);
  // "" until a function has failed.
  const std::string& error() const { return error_; }

  // Lines read so far (the preamble and the header included), of which blank ones.
  std::size_t lines() const { return lines_; }
  std::size_t blankLines() const { return blank_lines_; }

 private:
  // The next line that is not blank nor a comment (counted), or with `any` the next one.
  bool nextLine(std::string& line, bool any);
  std::size_t lookup(const std::string& key) const;  // has()'s column, npos when absent
  std::size_t index(const std::string& key) const;   // lookup's, throws when absent
  std::string atColumn(std::size_t i) const;         // at() naming column i
  bool setError(const std::string& error);           // error() = `error` (+ kCutShortNote); false

  std::istream& in_;
  const std::string path_;
  TableFormat format_;
  std::vector<std::string> header_;
  std::map<std::string, std::size_t> columns_;  // the header's names (lower-case if so) -> index
  std::map<std::string, std::size_t> keys_;     // setKeys's
  bool keyed_ = false;
  std::vector<std::string> cells_;
  std::size_t lines_ = 0, blank_lines_ = 0;
  bool unterminated_ = false;  // the current line ended at the end of the file
  bool row_pending_ = false;   // readHeader's line was the first row (header_optional)
  std::string error_;
};

}  // namespace pdr_driver
