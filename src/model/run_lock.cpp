#include "model/run_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace crush {
namespace {

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

struct Holder {
  long pid = 0;
  std::string host;
};

// "pid=N host=H" of a lock file; pid 0 when it cannot be read.
Holder read_holder(const std::string &path) {
  Holder h;
  std::ifstream in(path);
  for (std::string word; in >> word;) {
    if (word.rfind("pid=", 0) == 0) h.pid = std::strtol(word.c_str() + 4, nullptr, 10);
    else if (word.rfind("host=", 0) == 0) h.host = word.substr(5);
  }
  return h;
}

bool alive(long pid) { return pid > 0 && (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// Creates the lock file only if there is none (O_EXCL); false when there is one.
bool create_lock(const std::string &path) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw std::runtime_error("cannot write the lock file " + path + ": " + std::strerror(errno));
  }
  const std::string text = "pid=" + std::to_string(static_cast<long>(getpid())) + " host=" + host_name() + "\n";
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  if (!written) {
    std::remove(path.c_str());
    throw std::runtime_error("cannot write the lock file " + path);
  }
  return true;
}

}  // namespace

std::string run_lock_path(const std::string &folder) { return folder + "/run.lock"; }

std::string take_run_lock(const std::string &folder) {
  const std::string path = run_lock_path(folder);
  if (create_lock(path)) return "";
  const Holder h = read_holder(path);
  const bool here = h.host.empty() || h.host == host_name();
  if (h.pid == static_cast<long>(getpid()) && here) return "";  // taken again by the same run
  if (!here || alive(h.pid)) {
    std::ostringstream what;
    what << "output folder '" << folder << "' is in use by another run: process " << h.pid << " on "
         << (h.host.empty() ? host_name() : h.host) << " (lock file " << path
         << "); wait for it to end, or give another out";
    if (!here) what << " (a lock of another host is never taken as stale: remove it if that run is gone)";
    throw std::runtime_error(what.str());
  }
  std::remove(path.c_str());
  if (!create_lock(path))
    throw std::runtime_error("output folder '" + folder + "' was taken by another run just now (lock file " + path + ")");
  return "took over the stale lock " + path + " of process " + std::to_string(h.pid) + " (no such process)";
}

void release_run_lock(const std::string &folder) {
  const std::string path = run_lock_path(folder);
  const Holder h = read_holder(path);
  if (h.pid == static_cast<long>(getpid()) && (h.host.empty() || h.host == host_name())) std::remove(path.c_str());
}

}  // namespace crush
