#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "pdr_fuzzy/io/steps_csv.h"
#include "pdr_fuzzy/rule_base.h"

using namespace pdr_fuzzy;

TEST(StepsCsv, ReadsColumnsByNameAndNamesBadCells) {
  const std::string path = ::testing::TempDir() + "/steps.csv";
  {
    std::ofstream o(path);
    o << "t,strength,frequency,vertical_p2p,extra\n0.5,0.8,1.9,4.5,x\n1.0,0.9,2.0,5.0,y\n";
  }
  const Walk w = readStepsCsv(path, 1.4);
  ASSERT_EQ(w.steps.size(), 2u);
  EXPECT_DOUBLE_EQ(w.steps[1].frequency, 2.0);
  EXPECT_DOUBLE_EQ(w.steps[1].strength, 0.9);
  EXPECT_DOUBLE_EQ(w.steps[0].vertical_p2p, 4.5);
  EXPECT_DOUBLE_EQ(w.steps[0].period, 1.0 / 1.9);
  EXPECT_DOUBLE_EQ(w.distance, 1.4);
  auto errorOf = [&path](const std::string& text) {
    std::ofstream(path) << text;
    try {
      readStepsCsv(path, 1.0);
    } catch (const RuleBaseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(errorOf("t,frequency\n0,1\n").find(":1: header: column 'strength' missing"),
            std::string::npos);
  EXPECT_NE(errorOf("t,frequency,strength\n0,1.8,0.5\n0.5,fast,0.5\n")
                .find(":3: column 'frequency': expected a finite number, got 'fast'"),
            std::string::npos);
  EXPECT_NE(errorOf("t,frequency,strength\n0,1.8\n")
                .find(":2: expected 3 fields as in the header, got 2"),
            std::string::npos);
  // A decimal comma makes the row wider than the header: refused, not read as other columns.
  EXPECT_NE(errorOf("t,frequency,strength,vertical_p2p\n0,1,8,0.5,3.1\n")
                .find(":2: expected 4 fields as in the header, got 5"),
            std::string::npos);
  EXPECT_NE(errorOf("t,frequency,strength\n").find("no steps"), std::string::npos);
  // A column named twice: which one holds the values? Refused, not the last one taken.
  EXPECT_NE(errorOf("t,frequency,strength,frequency\n0,1.8,0.5,1.9\n")
                .find(":1: header: column 'frequency' appears twice"),
            std::string::npos);
  // A byte-order mark (a spreadsheet's "CSV UTF-8") and CRLF line ends are read through.
  std::ofstream(path) << "\xEF\xBB\xBFt,frequency,strength\r\n0,1.8,0.5\r\n0.5,1.9,0.6\r\n";
  const Walk bom = readStepsCsv(path, 1.0);
  ASSERT_EQ(bom.steps.size(), 2u);
  EXPECT_DOUBLE_EQ(bom.steps[1].frequency, 1.9);
  std::remove(path.c_str());
  EXPECT_THROW(readStepsCsv("/nonexistent.csv", 1.0), RuleBaseError);
}

// Numbers as the suite's other readers take them: decimal only. std::stod, which the reader
// used before, took all of these whole.
TEST(StepsCsv, RefusesWhatIsNotADecimalNumber) {
  const std::string path = ::testing::TempDir() + "/steps_syntax.csv";
  for (const std::string bad : {"1.", "0x1p1", "inf", "nan", " 2e"}) {
    std::ofstream(path) << "t,frequency,strength\n0," << bad << ",0.5\n";
    try {
      readStepsCsv(path, 1.0);
      ADD_FAILURE() << "'" << bad << "' was read";
    } catch (const RuleBaseError& e) {
      EXPECT_NE(std::string(e.what()).find(":2: column 'frequency': expected a finite number"),
                std::string::npos)
          << e.what();
    }
  }
  std::remove(path.c_str());
}

// A binary file given as steps (a gzip, a bag) or a folder: named, and its bytes quoted
// printably, not put on the terminal.
TEST(StepsCsv, QuotesBinaryTextPrintablyAndNamesAFolder) {
  const std::string path = ::testing::TempDir() + "/steps_binary.csv";
  std::ofstream(path) << "t,frequency,strength\n0,\x1f\x8b\x08,0.5\n";
  try {
    readStepsCsv(path, 1.0);
    ADD_FAILURE() << "read";
  } catch (const RuleBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("got '\\x1f\\x8b\\x08'"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "t,frequency,strength,\x01x,\x01x\n";
  try {
    readStepsCsv(path, 1.0);
    ADD_FAILURE() << "read";
  } catch (const RuleBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("column '\\x01x' appears twice"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
  try {
    readStepsCsv(::testing::TempDir(), 1.0);
    ADD_FAILURE() << "read";
  } catch (const RuleBaseError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
}
