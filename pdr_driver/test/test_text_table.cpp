// The suite's headed-table reader (pdr_driver/text_table.h) on its own: each TableFormat option,
// and each error naming the file, the line and the column in the three wordings.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "pdr_driver/text_table.h"

namespace pdr_driver {
namespace {

using Strings = std::vector<std::string>;
using Separator = TableFormat::Separator;
using Wording = TableFormat::Wording;

// The harness's and the steps' CSVs: comma-separated, no quotes, names as written.
TableFormat plainCsv(Wording wording) {
  TableFormat f;
  f.separator = Separator::kComma;
  f.quotes = false;
  f.case_sensitive = true;
  f.wording = wording;
  return f;
}

// The whole table: every row's cells of the header's columns, or the error.
struct Read {
  Strings header;
  std::vector<Strings> rows;
  std::string error;
  std::size_t lines = 0, blank = 0;
};

Read readAll(const std::string& text, const TableFormat& f = TableFormat()) {
  std::istringstream in(text);
  TextTable table(in, "t.csv", f);
  Read r;
  if (table.readHeader("t.csv: no header")) {
    r.header = table.header();
    while (table.next()) {
      Strings row;
      for (const std::string& name : table.header()) row.push_back(table.cell(name));
      r.rows.push_back(row);
    }
  }
  r.error = table.error();
  r.lines = table.lines();
  r.blank = table.blankLines();
  return r;
}

// The error of reading column `column` of every row as a number ("" when all are numbers).
std::string numberError(const std::string& text, const TableFormat& f, const std::string& column) {
  std::istringstream in(text);
  TextTable table(in, "t.csv", f);
  if (!table.readHeader("t.csv: no header")) return table.error();
  double v = 0.0;
  while (table.next())
    if (!table.number(column, v)) return table.error();
  return table.error();
}

TEST(TextTable, DefaultsAreTheRecordingReadersCsv) {
  // Comma-separated (the header has a comma), quoted cells with "" inside, cells trimmed, a BOM
  // and CRLF read past, blank lines skipped and counted, before the header too.
  const Read r = readAll(
      "\xEF\xBB\xBF\r\n  \n\"Time (s)\", ax ,\"say \"\"hi\"\"\"\r\n1, 2 ,\" a,b \"\r\n\n3,4,x");
  EXPECT_EQ(r.error, "");
  EXPECT_EQ(r.header, (Strings{"Time (s)", "ax", "say \"hi\""}));
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0], (Strings{"1", "2", " a,b "}));
  EXPECT_EQ(r.rows[1], (Strings{"3", "4", "x"}));
  EXPECT_EQ(r.lines, 6u);
  EXPECT_EQ(r.blank, 3u);
  // White space separates when the header has no comma.
  const Read w = readAll("t ax\tay\n1  2\t3\n");
  EXPECT_EQ(w.header, (Strings{"t", "ax", "ay"}));
  ASSERT_EQ(w.rows.size(), 1u);
  EXPECT_EQ(w.rows[0], (Strings{"1", "2", "3"}));
  // Names in any case; a name given twice in another case is refused.
  std::istringstream in("T,AX\n1,2\n");
  TextTable table(in, "t.csv", TableFormat());
  ASSERT_TRUE(table.readHeader("none"));
  EXPECT_EQ(table.find("ax"), 1u);
  EXPECT_TRUE(table.has("t"));
  EXPECT_EQ(readAll("t,ax,Ax\n").error, "t.csv:1: column 'Ax' appears twice");
  EXPECT_EQ(readAll("\n\n").error, "t.csv: no header");
  EXPECT_EQ(readAll("").error, "t.csv: no header");
}

TEST(TextTable, SeparatorsQuotesAndTrailingSeparators) {
  EXPECT_EQ(splitCells("a,,b,", TableFormat()), (Strings{"a", "", "b", ""}));
  TableFormat f = plainCsv(Wording::kHarness);
  EXPECT_EQ(splitCells("\"a\",b", f), (Strings{"\"a\"", "b"}));  // no quotes: part of the cell
  f.trailing_separator_ends_row = true;                          // std::getline's split
  EXPECT_EQ(splitCells("a,,b,", f), (Strings{"a", "", "b"}));
  EXPECT_EQ(splitCells("a,,", f), (Strings{"a", ""}));
  // White space after the separator that ends the line changes nothing: a CRLF line end reads
  // as an LF one ("a,\r" was {"a", ""}, one cell more than "a,").
  EXPECT_EQ(splitCells("a, ", f), (Strings{"a"}));
  EXPECT_EQ(splitCells("a,\r", f), splitCells("a,", f));
  EXPECT_EQ(splitCells("a,,\t\r", f), (Strings{"a", ""}));
  EXPECT_EQ(splitCells("", f), Strings{});
  EXPECT_EQ(splitCells(" \r", f), Strings{});
  EXPECT_EQ(splitCells("\ta ,\t b\t\r", f), (Strings{"a", "b"}));  // spaces, tabs, CR trimmed
  f.separator = Separator::kWhiteSpace;
  EXPECT_EQ(splitCells(" a \t b,c ", f), (Strings{"a", "b,c"}));
  // A trailing comma on every line: the same width either way, one column more without the
  // option.
  EXPECT_EQ(readAll("t,x,\n1,2,\n").header, (Strings{"t", "x", ""}));
  f = plainCsv(Wording::kHarness);
  f.trailing_separator_ends_row = true;
  for (const std::string text : {"t,x,\n1,2,\n", "t,x,\r\n1,2,\r\n"}) {
    const Read r = readAll(text, f);
    EXPECT_EQ(r.error, "") << text;
    EXPECT_EQ(r.header, (Strings{"t", "x"})) << text;
    ASSERT_EQ(r.rows.size(), 1u) << text;
    EXPECT_EQ(r.rows[0], (Strings{"1", "2"})) << text;
  }
  // A quoted number is a number with quotes, not without.
  EXPECT_EQ(numberError("t,x\n1,\"2\"\n", TableFormat(), "x"), "");
  EXPECT_EQ(numberError("t,x\n1,\"2\"\n", f, "x"),
            "t.csv: line 2, column 'x': '\"2\"' is not a finite number");
}

TEST(TextTable, HeaderOnTheFirstLineCommentsAndCase) {
  // The header on the first line whatever it holds: a blank one is a header without names.
  TableFormat f = plainCsv(Wording::kHarness);
  f.header_on_first_line = true;
  f.trailing_separator_ends_row = true;  // an empty line: no cell
  std::istringstream first("\nt,x\n1,2\n");
  TextTable table(first, "t.csv", f);
  ASSERT_TRUE(table.readHeader("none"));
  EXPECT_EQ(table.header(), Strings{});
  EXPECT_FALSE(table.require({"t"}));
  EXPECT_EQ(table.error(), "t.csv: line 1: missing column 't'");
  // Without the option the header is the first line that is not blank (line 2).
  const Read skipped = readAll("\nt,x\n1,2\n", plainCsv(Wording::kHarness));
  EXPECT_EQ(skipped.header, (Strings{"t", "x"}));
  EXPECT_EQ(skipped.blank, 1u);
  // '#' lines are comments with the option (before the header too), a header without it.
  f = plainCsv(Wording::kSteps);
  f.comment_lines = true;
  // An indented '#' starts a comment too (the calibration recordings' rule).
  const Read c = readAll("# steps\nt,x\n#1,2\n \t# 5,6\n3,4\n", f);
  EXPECT_EQ(c.error, "");
  EXPECT_EQ(c.header, (Strings{"t", "x"}));
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0], (Strings{"3", "4"}));
  EXPECT_EQ(c.lines, 5u);
  EXPECT_EQ(c.blank, 0u);
  EXPECT_EQ(readAll("# steps\nt,x\n", plainCsv(Wording::kSteps)).header, Strings{"# steps"});
  // Names as written: T is not t, and t and T are two columns.
  std::istringstream in("T,t\n1,2\n");
  TextTable sensitive(in, "t.csv", plainCsv(Wording::kHarness));
  ASSERT_TRUE(sensitive.readHeader("none"));
  EXPECT_EQ(sensitive.find("T"), 0u);
  EXPECT_EQ(sensitive.find("t"), 1u);
  EXPECT_EQ(sensitive.find("x"), std::string::npos);
  std::istringstream upper("T,X\n1,2\n");
  TextTable only_upper(upper, "t.csv", plainCsv(Wording::kHarness));
  ASSERT_TRUE(only_upper.readHeader("none"));
  EXPECT_FALSE(only_upper.has("x"));
  EXPECT_TRUE(only_upper.has("X"));
}

TEST(TextTable, RowWidth) {
  EXPECT_EQ(readAll("t,x\n1,2\n1,2,3\n").error,
            "t.csv:3: expected 2 fields as in the header, got 3");
  EXPECT_EQ(readAll("t,x\n1\n", plainCsv(Wording::kHarness)).error,
            "t.csv: line 2: 1 values, the header has 2 columns");
  EXPECT_EQ(readAll("t,x\n1,2\n1", plainCsv(Wording::kHarness)).error,
            "t.csv: line 3: 1 values, the header has 2 columns (the last line, without a line "
            "end: is the file cut short?)");
  // Without same_width: a wider row is read, a narrower one's absent cell is "" and not a number.
  TableFormat f = plainCsv(Wording::kSteps);
  f.same_width = false;
  const Read r = readAll("t,x\n1,2,3\n4\n", f);
  EXPECT_EQ(r.error, "");
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(r.rows[0], (Strings{"1", "2"}));
  EXPECT_EQ(r.rows[1], (Strings{"4", ""}));
  EXPECT_EQ(numberError("t,x\n1,2,3\n4\n", f, "x"), "t.csv:3: column 'x': missing value");
}

// Each wording's errors name the file, the line and the column; a last line without a line end
// says so.
TEST(TextTable, ErrorsNameTheFileTheLineAndTheColumn) {
  const std::string bad = "t,x\n1,2\n2,\x01y\n";
  EXPECT_EQ(numberError(bad, TableFormat(), "x"),
            "t.csv:3: column x: '\\x01y' is not a finite number");
  EXPECT_EQ(numberError(bad, plainCsv(Wording::kHarness), "x"),
            "t.csv: line 3, column 'x': '\\x01y' is not a finite number");
  EXPECT_EQ(numberError(bad, plainCsv(Wording::kSteps), "x"),
            "t.csv:3: column 'x': expected a finite number, got '\\x01y'");
  EXPECT_EQ(numberError("t,x\n1,2\n2,1.", plainCsv(Wording::kSteps), "x"),
            "t.csv:3: column 'x': expected a finite number, got '1.' (the last line, without a "
            "line end: is the file cut short?)");
  EXPECT_EQ(readAll("t,x,x\n", plainCsv(Wording::kHarness)).error,
            "t.csv: line 1: column 'x' appears twice");
  EXPECT_EQ(readAll("\nt,x,x\n", plainCsv(Wording::kSteps)).error,
            "t.csv:2: header: column 'x' appears twice");
  for (const auto& [wording, message] : std::vector<std::pair<Wording, std::string>>{
           {Wording::kRecording, "t.csv:1: header has no column 'y' (need t, y)"},
           {Wording::kHarness, "t.csv: line 1: missing column 'y' (need t, y)"},
           {Wording::kSteps, "t.csv:1: header: column 'y' missing (need t, y)"}}) {
    std::istringstream in("t,x\n1,2");
    TextTable table(in, "t.csv", plainCsv(wording));
    ASSERT_TRUE(table.readHeader("none"));
    EXPECT_TRUE(table.require({"t", "x"}));
    EXPECT_FALSE(table.require({"t", "y", "z"}, "need t, y"));
    EXPECT_EQ(table.error(), message);
    ASSERT_TRUE(table.next());
    EXPECT_FALSE(table.fail("t too late"));
    EXPECT_EQ(table.error(), table.at() + "t too late" + text::kCutShortNote);
  }
}

// header_optional: the first line is the header when its first cell is not a number, else the
// first row, read by next() under the names setHeader gives (the calibration CSV).
TEST(TextTable, AnOptionalHeader) {
  TableFormat f = plainCsv(Wording::kHarness);
  f.comment_lines = true;
  f.header_optional = true;
  EXPECT_EQ(readAll("t,x\n1,2\n", f).header, (Strings{"t", "x"}));
  EXPECT_EQ(readAll("nan,x\n1,2\n", f).header, (Strings{"nan", "x"}));  // not a number
  std::istringstream in("\n# c\n1,2\n3,y\n");
  TextTable table(in, "t.csv", f);
  ASSERT_TRUE(table.readHeader("t.csv: empty"));
  EXPECT_EQ(table.header(), Strings{});
  EXPECT_EQ(table.lines(), 3u);
  ASSERT_TRUE(table.setHeader({"t", "x"}));
  double v = 0.0;
  ASSERT_TRUE(table.next());
  EXPECT_EQ(table.lines(), 3u);
  ASSERT_TRUE(table.number("x", v));
  EXPECT_EQ(v, 2.0);
  ASSERT_TRUE(table.next());
  EXPECT_FALSE(table.number("x", v));
  EXPECT_EQ(table.error(), "t.csv: line 4, column 'x': 'y' is not a finite number");
  EXPECT_FALSE(table.next());
  // The first row is held to the width of the names as any other.
  std::istringstream narrow("1\n");
  TextTable short_row(narrow, "t.csv", f);
  ASSERT_TRUE(short_row.readHeader("none"));
  ASSERT_TRUE(short_row.setHeader({"t", "x"}));
  EXPECT_FALSE(short_row.next());
  EXPECT_EQ(short_row.error(), "t.csv: line 1: 1 values, the header has 2 columns");
  // Without the option a line of numbers is a header.
  EXPECT_EQ(readAll("1,2\n3,4\n", plainCsv(Wording::kHarness)).header, (Strings{"1", "2"}));
  EXPECT_EQ(readAll("\n", f).error, "t.csv: no header");
}

// Numbers in the syntax of decimal_number.h: what std::strtod takes besides is refused.
TEST(TextTable, NumbersAreDecimalAndFinite) {
  // 1e-400 underflows (strtod's ERANGE): refused as the recording readers always did.
  std::istringstream in("v\n-.5e-3\n+2\n1.\n0x1p1\ninf\nnan\n1e400\n1e-400\n 7 \n");
  TextTable table(in, "t.csv", TableFormat());
  ASSERT_TRUE(table.readHeader("none"));
  std::vector<double> read;
  Strings refused;
  while (table.next()) {
    double v = 0.0;
    if (table.number("v", v))
      read.push_back(v);
    else
      refused.push_back(table.cell("v"));
  }
  EXPECT_EQ(read, (std::vector<double>{-0.5e-3, 2.0, 7.0}));
  EXPECT_EQ(refused, (Strings{"1.", "0x1p1", "inf", "nan", "1e400", "1e-400"}));
}

// A table without a header line, its columns by position; the caller's names for the columns
// (setKeys); a preamble read before the table counted in the line numbers.
TEST(TextTable, PositionalColumnsKeysAndAPreamble) {
  std::istringstream in(
      "\xEF\xBB\xBF"
      "5,6,7\n8,9,ten\n");
  TextTable table(in, "t.csv", TableFormat());
  ASSERT_TRUE(table.setHeader({"Time", "Acc x", "Acc y"}));
  table.setKeys({{"t", 0}, {"ax", 1}, {"ay", 2}});
  EXPECT_TRUE(table.has("ax"));
  EXPECT_FALSE(table.has("Acc x"));  // the keys replace the header's names
  EXPECT_FALSE(table.require({"t", "gx"}));
  EXPECT_EQ(table.error(), "t.csv:0: header has no column 'gx'");
  double v[3] = {0, 0, 0};
  ASSERT_TRUE(table.next());
  ASSERT_TRUE(table.numbers("t", "ax", "ay", v));
  EXPECT_EQ(v[2], 7.0);
  ASSERT_TRUE(table.next());
  EXPECT_FALSE(table.numbers("t", "ax", "ay", v));
  EXPECT_EQ(table.error(), "t.csv:2: column Acc y: 'ten' is not a finite number");
  EXPECT_FALSE(TextTable(in, "t.csv", TableFormat()).setHeader({"a", "A"}));

  std::istringstream rest("t x\n1 2\n1 2 3\n");
  TableFormat f;
  f.separator = Separator::kWhiteSpace;
  TextTable after(rest, "t.txt", f, 1);
  ASSERT_TRUE(after.readHeader("none"));
  EXPECT_EQ(after.lines(), 2u);
  ASSERT_TRUE(after.next());
  EXPECT_FALSE(after.next());
  EXPECT_EQ(after.error(), "t.txt:4: expected 2 fields as in the header, got 3");
}

}  // namespace
}  // namespace pdr_driver
