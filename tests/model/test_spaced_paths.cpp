// -var values with spaces that name paths reach a deck as links without spaces
// (src/model/spaced_paths.h).
#include "model/spaced_paths.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace crush;
namespace fs = std::filesystem;

namespace {

// A fresh folder with spaces in its path, under the test's temporary folder.
fs::path spaced_folder(const std::string &test) {
  const fs::path dir = fs::temp_directory_path() / ("spaced paths " + test + " " + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path &file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(SpacedPaths, WhitespaceIsSpaceTabOrLineBreak) {
  EXPECT_TRUE(has_whitespace("a b"));
  EXPECT_TRUE(has_whitespace("a\tb"));
  EXPECT_TRUE(has_whitespace("a\nb"));
  EXPECT_FALSE(has_whitespace("a_b/c.stl"));
}

TEST(SpacedPaths, AFileWithASpaceIsReadThroughALinkWithout) {
  const fs::path dir = spaced_folder("file");
  const fs::path stl = dir / "my rock.stl";
  std::ofstream(stl) << "solid rock\n";
  SpacedPaths paths(fs::temp_directory_path().string());
  const std::string link = paths.alias("particle_stl", stl.string());
  EXPECT_FALSE(has_whitespace(link));
  EXPECT_EQ(fs::path(link).filename(), "my_rock.stl");  // the name still says which file it is
  EXPECT_EQ(read_text(link), "solid rock\n");
  EXPECT_EQ(fs::canonical(link), fs::canonical(stl));
  paths.remove();
  EXPECT_FALSE(fs::exists(fs::symlink_status(link)));
  EXPECT_FALSE(fs::exists(fs::path(link).parent_path().parent_path()));  // the private folder went too
  EXPECT_EQ(read_text(stl), "solid rock\n");  // what it led to stays
  fs::remove_all(dir);
}

TEST(SpacedPaths, APathWithoutSpacesIsItsOwnAlias) {
  SpacedPaths paths(fs::temp_directory_path().string());
  EXPECT_EQ(paths.alias("out", "out/plate"), "out/plate");
}

TEST(SpacedPaths, TheCommandLinesSpacedPathsAreReplacedAndNothingElse) {
  const fs::path dir = spaced_folder("command line");
  const fs::path restart = dir / "run 1.restart";
  std::ofstream(restart) << "x";
  const std::string out = (dir / "runs here" / "plate").string();  // does not exist yet
  std::vector<std::string> args = {"liggghts-crush", "-in", "in.deck", "-var", "out", out,
                                   "-var", "restart", restart.string(), "-var", "label", "not a path",
                                   "-var", "speed", "25.2", "-log", "none"};
  SpacedPaths paths(fs::temp_directory_path().string());
  const std::vector<std::string> notes = paths.alias_command_line(args, {"out"});
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_TRUE(fs::is_directory(out));  // an output folder is created to be linked
  EXPECT_EQ(fs::canonical(args[5]), fs::canonical(out));
  EXPECT_EQ(fs::canonical(args[8]), fs::canonical(restart));
  EXPECT_FALSE(has_whitespace(args[5]));
  EXPECT_FALSE(has_whitespace(args[8]));
  EXPECT_EQ(args[11], "not a path");  // no such file or folder: LIGGGHTS's own splitting
  EXPECT_EQ(args[14], "25.2");
  EXPECT_EQ(args[15], "-log");
  EXPECT_EQ(notes[0], "-var out '" + out + "' has a space, so the deck reads it as " + args[5] +
                          ", a link to the same folder (removed at the end of the run)");
  // A file written through the link is in the spaced folder.
  std::ofstream(fs::path(args[5]) / "ledger.csv") << "ok";
  paths.remove();
  EXPECT_EQ(read_text(fs::path(out) / "ledger.csv"), "ok");
  fs::remove_all(dir);
}

TEST(SpacedPaths, EveryValueOfAnIndexVariableIsLookedAt) {
  const fs::path dir = spaced_folder("values");
  std::ofstream(dir / "a 1.stl") << "1";
  std::ofstream(dir / "a 2.stl") << "2";
  std::vector<std::string> args = {"liggghts-crush", "-var", "shapes", (dir / "a 1.stl").string(),
                                   (dir / "a 2.stl").string(), "-in", "in.deck"};
  SpacedPaths paths(fs::temp_directory_path().string());
  EXPECT_EQ(paths.alias_command_line(args, {}).size(), 2u);
  EXPECT_EQ(read_text(args[3]), "1");
  EXPECT_EQ(read_text(args[4]), "2");
  EXPECT_NE(args[3], args[4]);
  EXPECT_EQ(args[5], "-in");
  fs::remove_all(dir);
}

TEST(SpacedPaths, ATempRootWithSpacesFallsBackToTmp) {
  const fs::path dir = spaced_folder("root");
  std::ofstream(dir / "f g") << "x";
  SpacedPaths paths(dir.string());
  const std::string link = paths.alias("f", (dir / "f g").string());
  EXPECT_EQ(link.rfind("/tmp/liggghts-crush-", 0), 0u) << link;
  fs::remove_all(dir);
}
