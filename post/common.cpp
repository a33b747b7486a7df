// crush-post: options, output files and process helpers shared by the sub-commands.
#include "post/post.h"

#include "model/ledger.h"

#include <cstdarg>
#include <cstdio>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>

extern char **environ;

namespace crush::post {
namespace {
std::vector<std::string> g_command_line;
}

ProductOptions MeasureOptions::product_options() const {
  ProductOptions o;
  try {
    o.size = parse_size_definition(size);
  } catch (const std::runtime_error &e) {
    throw std::runtime_error(std::string("--size: ") + e.what());
  }
  o.bin_mm = bin_mm;
  o.sieves_mm = sieves_mm;
  return o;
}

void add_measure_options(CLI::App &command, MeasureOptions &options) {
  command.add_option("--size", options.size, "size of a fragment: d_eq (volume-equivalent diameter) or d_sieve")
      ->check(CLI::IsMember({"d_eq", "d_sieve"}))
      ->capture_default_str();
  command.add_option("--bin", options.bin_mm, "width in mm of the distribution and eta bins (from 0)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command.add_option("--sieves", options.sieves_mm, "sieve apertures in mm, comma-separated")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
}

void write_outputs(const std::vector<OutputFile> &files) {
  for (const OutputFile &f : files) write_text_atomically(f.path, f.text);
}

std::string format(const char *fmt, ...) {
  char buffer[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

void set_command_line(int argc, char **argv) { g_command_line.assign(argv, argv + argc); }
const std::vector<std::string> &command_line() { return g_command_line; }

int run_program(const std::vector<std::string> &argv, const std::string &cwd) {
  std::vector<char *> args;
  for (const std::string &a : argv) args.push_back(const_cast<char *>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run " + argv[0] + " (is it installed?)");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw std::runtime_error("lost the process of " + argv[0]);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace crush::post
