#include "model/deck_root.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace crush {
namespace {

bool holds_decks(const std::filesystem::path &dir) {
  std::error_code ignored;
  return !dir.empty() && std::filesystem::exists(dir / "input" / "common" / "output.in", ignored);
}

}  // namespace

std::string deck_root() {
  namespace fs = std::filesystem;
  if (const char *given = std::getenv("CRUSH_ROOT"); given && *given) return given;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = exe.parent_path().parent_path() / CRUSH_INSTALL_DATADIR;
    if (holds_decks(installed)) return installed.lexically_normal().string();
  }
  if (holds_decks(CRUSH_SOURCE_DIR)) return CRUSH_SOURCE_DIR;
  return ".";
}

}  // namespace crush
