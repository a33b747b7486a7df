// The lines a breakage file may hold (src/model/breakage_file.h): what crush-calibrate writes is
// accepted, anything else is refused naming the file, the line and what is allowed.
#include "model/breakage_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace crush;

namespace {

std::string write(const std::string &name, const std::string &text) {
  const std::string path = (std::filesystem::temp_directory_path() / ("crush_breakage_file_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

// The message of the refusal of a file with this text.
std::string refusal(const std::string &name, const std::string &text) {
  const std::string path = write(name, text);
  try {
    check_breakage_file(path);
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BreakageFile, TheCalibrationsOwnFileIsAccepted) {
  const std::string path = write("fit.in",
                                 "# Breakage parameters fitted by crush-calibrate dem\n"
                                 "variable tav_sigma2      equal 0.09\nvariable tav_A           equal 30.5   # %\n"
                                 "variable tav_b_prime     equal 0.033\n\n"
                                 "variable t10_norm        index e50b\nvariable progeny         index gaudin-schumann\n"
                                 "variable inherited       index count\n");
  EXPECT_NO_THROW(check_breakage_file(path));
}

TEST(BreakageFile, EachBadLineIsNamedWithWhatIsAllowed) {
  EXPECT_NE(refusal("cmd", "variable tav_A equal 30\nrun 1000\n").find("crush_breakage_file_cmd:2: 'run 1000' is not allowed; allowed are '#' comments"),
            std::string::npos);
  EXPECT_NE(refusal("name", "variable tav_a equal 30\n").find(":1: variable 'tav_a' is not a breakage variable"), std::string::npos);
  EXPECT_NE(refusal("style", "variable tav_A index 30\n").find(":1: variable tav_A is style 'index'; allowed is equal"), std::string::npos);
  EXPECT_NE(refusal("value", "variable tav_A equal 30%\n").find(":1: variable tav_A: '30%' is not a number"), std::string::npos);
  EXPECT_NE(refusal("word", "variable progeny index cubic\n").find(":1: variable progeny: 'cubic' is not allowed; allowed are linear, gaudin-schumann, beta"),
            std::string::npos);
  EXPECT_NE(refusal("table", "variable progeny index beta\nvariable beta_table index /nonexistent/t.txt\n")
                .find(":2: variable beta_table: cannot read '/nonexistent/t.txt'"),
            std::string::npos);
  EXPECT_NE(refusal("istyle", "variable inherited equal 1\n").find("variable inherited is style 'equal'; allowed is index"), std::string::npos);
  EXPECT_NE(refusal("empty", "# nothing\n\n").find("sets no breakage variable"), std::string::npos);
}

TEST(BreakageFile, AMissingFileIsNamed) {
  try {
    check_breakage_file("/nonexistent/fit.in");
    FAIL() << "no refusal";
  } catch (const std::invalid_argument &e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot read '/nonexistent/fit.in'", 0), 0u) << e.what();
  }
}
