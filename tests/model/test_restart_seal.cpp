// The seal of restart files (src/model/restart_seal.h): an intact file gives back its identity; an
// empty, cut-short, foreign or damaged one is refused with what is wrong.
#include "model/restart_seal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

using namespace crush;

namespace {
std::string write_file(const std::string &name, const std::string &bytes) {
  const std::string path = (std::filesystem::temp_directory_path() / ("crush_seal_" + name)).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string refusal(const std::string &path) {
  try {
    check_restart_seal(path);
  } catch (const std::invalid_argument &e) {
    return e.what();
  }
  return "";
}

std::string sealed(const std::string &name) {
  const std::string path = write_file(name, std::string("LIGGGHTS restart bytes \0\1\2", 26));
  seal_restart_file(path, "deck=impact_plate\n");
  return path;
}

std::string bytes_of(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(RestartSeal, AnIntactFileGivesItsIdentity) {
  const std::string path = sealed("intact");
  EXPECT_EQ(std::filesystem::file_size(path), 26u + 18u + kRestartSealBytes);
  const std::string identity = check_restart_seal(path);
  EXPECT_EQ(identity_value(identity, "deck"), "impact_plate");
  EXPECT_EQ(identity_value(identity, "seed"), "");
}

TEST(RestartSeal, EmptyCutShortForeignAndDamagedFilesAreRefused) {
  const std::string empty = write_file("empty", "");
  EXPECT_EQ(refusal(empty), "'" + empty + "' is empty (0 bytes)");
  const std::string whole = bytes_of(sealed("whole"));
  const std::string cut = write_file("cut", whole.substr(0, whole.size() - 5));
  EXPECT_EQ(refusal(cut), "'" + cut + "' is cut short or not a restart file of liggghts-crush (no seal at its end)");
  const std::string foreign = write_file("foreign", "# a text file, not a restart\n");
  EXPECT_EQ(refusal(foreign), "'" + foreign + "' is cut short or not a restart file of liggghts-crush (no seal at its end)");
  std::string flipped = whole;
  flipped[3] ^= 1;
  const std::string damaged = write_file("damaged", flipped);
  EXPECT_EQ(refusal(damaged), "'" + damaged + "' is damaged: its checksum differs from its seal's");
  EXPECT_EQ(refusal("/nonexistent/restart"), "cannot read '/nonexistent/restart'");
}
