// Paths with spaces on a LIGGGHTS command line (docs/runs.md "Paths with spaces"). LIGGGHTS
// substitutes ${NAME} into a deck line before it splits the line into words at whitespace (and does
// not substitute inside quotes), so `-var out "my runs/a"` would reach the deck as two words. A
// -var value with whitespace that names a path is therefore given to the deck as a link without
// whitespace to the same file or folder, in a private folder of this process (removed with it).
#ifndef CRUSH_MODEL_SPACED_PATHS_H
#define CRUSH_MODEL_SPACED_PATHS_H

#include <string>
#include <vector>

namespace crush {

// Whether text holds a space, tab or line break (where LIGGGHTS splits a line into words).
bool has_whitespace(const std::string &text);

class SpacedPaths {
 public:
  // The private folder goes under `temp_root` (e.g. $TMPDIR or /tmp), created when first needed.
  explicit SpacedPaths(std::string temp_root);
  ~SpacedPaths();  // remove()
  SpacedPaths(const SpacedPaths &) = delete;
  SpacedPaths &operator=(const SpacedPaths &) = delete;

  // A path without whitespace that leads to `path` (an existing file or folder): `path` itself if
  // it has none, else a link PRIVATE/NAME/BASENAME (whitespace in BASENAME made '_') to its
  // absolute path. Throws std::runtime_error when the link cannot be made.
  std::string alias(const std::string &name, const std::string &path);

  // The values of the -var (or -v) NAME VALUE... arguments in `args` (argv, program name first)
  // that hold whitespace and name a path, replaced by alias(): an existing file or folder, or for
  // NAME in `folders` (output folders such as out) a folder created now if it does not exist.
  // Other values are left as they are (LIGGGHTS's own behaviour). Returns one sentence per value
  // replaced, saying what the deck reads instead.
  std::vector<std::string> alias_command_line(std::vector<std::string> &args, const std::vector<std::string> &folders);

  // Removes the links and the private folder (never what they lead to).
  void remove();

 private:
  std::string temp_root_;
  std::string folder_;  // the private folder, "" until the first alias
  std::vector<std::string> made_;  // links and subfolders, in the order made
};

}  // namespace crush

#endif
