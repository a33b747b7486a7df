// Unused -var names and the near-miss suggestion (src/model/deck_variables.h); the one-run-per-folder
// lock (src/model/run_lock.h).
#include "model/deck_variables.h"
#include "model/run_lock.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace crush;

TEST(DeckVariables, CommandLineNamesAfterVarAndV) {
  const char *argv[] = {"liggghts-crush", "-in", "deck", "-var", "speed", "25", "-v", "shape", "5", "-log", "none"};
  EXPECT_EQ(command_line_variables(11, const_cast<char **>(argv)), (std::vector<std::string>{"speed", "shape"}));
}

TEST(DeckVariables, NearMissIsTheClosestNameWithinTwoEdits) {
  const std::vector<std::string> own = {"speed", "shape", "seed", "tend", "out"};
  EXPECT_EQ(near_miss("spead", own), "speed");
  EXPECT_EQ(near_miss("sed", own), "seed");
  EXPECT_EQ(near_miss("rpm", own), "");      // nothing near
  EXPECT_EQ(near_miss("ou", own), "");       // a short name is not a near miss of a short one
}

TEST(DeckVariables, ADeckTextNamesAVariableByReference) {
  const std::string deck = "run 100\nif \"${save} == 1\" then \"write_restart ${restart_to}\"\nprint $x\nfix p all print 1 v_e_mech\n";
  EXPECT_TRUE(names_variable(deck, "save"));
  EXPECT_TRUE(names_variable(deck, "restart_to"));
  EXPECT_TRUE(names_variable(deck, "x"));
  EXPECT_TRUE(names_variable(deck, "e_mech"));
  EXPECT_FALSE(names_variable(deck, "e_me"));   // v_e_mech is not v_e_me
  EXPECT_FALSE(names_variable(deck, "restart"));  // ${restart_to} is not ${restart}
}

TEST(DeckVariables, MessageNamesTheVariableTheDecksVariablesAndANearMiss) {
  const std::vector<std::string> unused = unused_variables({"speed", "spead", "rpm", "spead"}, {"speed", "seed"});
  ASSERT_EQ(unused, (std::vector<std::string>{"spead", "rpm"}));
  EXPECT_EQ(unused_variables_message(unused, {"speed", "seed", "tend", "speed"}),
            "variable 'spead' is not used by this deck; its variables are seed, speed, tend; the nearest is 'speed'; "
            "not used either: 'rpm'");
  EXPECT_EQ(unused_variables_message({}, {"speed"}), "");
}

namespace {
std::string fresh_folder(const std::string &name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("crush_lock_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}
}  // namespace

TEST(RunLock, TakenOnceAndReleased) {
  const std::string dir = fresh_folder("once");
  EXPECT_EQ(take_run_lock(dir), "");
  std::ifstream in(run_lock_path(dir));
  std::string word;
  in >> word;
  EXPECT_EQ(word, "pid=" + std::to_string(getpid()));
  EXPECT_EQ(take_run_lock(dir), "");  // the same process again
  release_run_lock(dir);
  EXPECT_FALSE(std::filesystem::exists(run_lock_path(dir)));
}

TEST(RunLock, ALiveOtherProcessHoldsTheFolder) {
  const std::string dir = fresh_folder("alive");
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  std::ofstream(run_lock_path(dir)) << "pid=1 host=" << host << "\n";  // init: always alive
  try {
    take_run_lock(dir);
    FAIL() << "lock of process 1 taken";
  } catch (const std::runtime_error &e) {
    EXPECT_EQ(std::string(e.what()), "output folder '" + dir + "' is in use by another run: process 1 on " + host +
                                         " (lock file " + dir + "/run.lock); wait for it to end, or give another out");
  }
  release_run_lock(dir);  // not ours: stays
  EXPECT_TRUE(std::filesystem::exists(run_lock_path(dir)));
}

TEST(RunLock, AStaleLockIsTakenOver) {
  const std::string dir = fresh_folder("stale");
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  waitpid(child, &status, 0);  // gone: its pid names no process now
  std::ofstream(run_lock_path(dir)) << "pid=" << child << " host=" << host << "\n";
  EXPECT_EQ(take_run_lock(dir), "took over the stale lock " + dir + "/run.lock of process " + std::to_string(child) +
                                    " (no such process)");
  release_run_lock(dir);
  EXPECT_FALSE(std::filesystem::exists(run_lock_path(dir)));
}
