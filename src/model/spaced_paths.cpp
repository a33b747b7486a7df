#include "model/spaced_paths.h"

#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace crush {

namespace fs = std::filesystem;

bool has_whitespace(const std::string &text) { return text.find_first_of(" \t\n\v\f\r") != std::string::npos; }

SpacedPaths::SpacedPaths(std::string temp_root) : temp_root_(std::move(temp_root)) {}

SpacedPaths::~SpacedPaths() { remove(); }

std::string SpacedPaths::alias(const std::string &name, const std::string &path) {
  if (!has_whitespace(path)) return path;
  if (folder_.empty()) {
    const std::string root = temp_root_.empty() || has_whitespace(temp_root_) ? "/tmp" : temp_root_;
    std::string pattern = root + "/liggghts-crush-XXXXXX";
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot make a folder for links to paths with spaces under " + root);
    folder_ = pattern;
  }
  std::error_code error;
  std::string sub = folder_ + "/" + name;
  for (int k = 2; fs::exists(fs::symlink_status(sub, error)); ++k) sub = folder_ + "/" + name + "." + std::to_string(k);
  if (!fs::create_directory(sub, error))
    throw std::runtime_error("cannot make the folder " + sub + " for a link to '" + path + "': " + error.message());
  made_.push_back(sub);
  std::string base = fs::path(path).lexically_normal().filename().string();
  if (base.empty() || base == "." || base == "..") base = name;
  std::replace_if(base.begin(), base.end(), [](char c) { return has_whitespace(std::string(1, c)); }, '_');
  const std::string link = sub + "/" + base;
  fs::create_symlink(fs::absolute(path, error).lexically_normal(), link, error);
  if (error) throw std::runtime_error("cannot link " + link + " to '" + path + "': " + error.message());
  made_.push_back(link);
  return link;
}

std::vector<std::string> SpacedPaths::alias_command_line(std::vector<std::string> &args,
                                                         const std::vector<std::string> &folders) {
  std::vector<std::string> notes;
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] != "-var" && args[i] != "-v") continue;
    const std::string name = args[i + 1];
    const bool folder = std::find(folders.begin(), folders.end(), name) != folders.end();
    // LIGGGHTS's rule: the values run up to the next argument starting with '-'.
    for (i += 2; i < args.size() && (args[i].empty() || args[i][0] != '-'); ++i) {
      std::string &value = args[i];
      if (!has_whitespace(value)) continue;
      std::error_code error;
      if (folder) fs::create_directories(value, error);
      if (!fs::exists(value, error)) continue;
      const std::string link = alias(name, value);
      notes.push_back("-var " + name + " '" + value + "' has a space, so the deck reads it as " + link +
                      ", a link to the same " + (fs::is_directory(value, error) ? "folder" : "file") +
                      " (removed at the end of the run)");
      value = link;
    }
    --i;  // the loop's ++i comes next
  }
  return notes;
}

void SpacedPaths::remove() {
  std::error_code ignored;
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ignored);  // a link, or an empty folder
  made_.clear();
  if (!folder_.empty()) fs::remove(folder_, ignored);
  folder_.clear();
}

}  // namespace crush
