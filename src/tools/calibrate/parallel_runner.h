// crush-calibrate dem and validate: the runs of a batch side by side, one liggghts-crush process
// per worker thread, and where that executable is.
#ifndef CRUSH_TOOLS_CALIBRATE_PARALLEL_RUNNER_H
#define CRUSH_TOOLS_CALIBRATE_PARALLEL_RUNNER_H

#include "calibration/plate_run.h"

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace crush::calibrate {

namespace dem = crush::calibration::dem;

// liggghts-crush beside this executable (both are built into the build folder).
inline std::string default_liggghts() {
  std::error_code error;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? "liggghts-crush" : (self.parent_path() / "liggghts-crush").string();
}

// The runs of a batch on a shared pool of `jobs` worker threads, one liggghts-crush process each.
class ParallelRunner {
 public:
  ParallelRunner(const dem::TesterRunner &runner, int jobs)
      : runner_(runner), pool_(static_cast<std::size_t>(jobs)) {}
  ~ParallelRunner() { pool_.join(); }
  std::vector<dem::RunResult> operator()(const std::vector<dem::RunRequest> &requests,
                                         int &cached) {
    std::vector<std::future<std::pair<dem::RunResult, bool>>> futures;
    for (const dem::RunRequest &r : requests) {
      auto task =
          std::make_shared<std::packaged_task<std::pair<dem::RunResult, bool>()>>([this, r] {
            bool was_cached = false;
            dem::RunResult result = runner_.run(r, &was_cached);
            return std::make_pair(result, was_cached);
          });
      futures.push_back(task->get_future());
      boost::asio::post(pool_, [task] { (*task)(); });
    }
    std::vector<dem::RunResult> results;
    cached = 0;
    for (auto &f : futures) {
      auto [result, was_cached] = f.get();  // rethrows a failed run
      results.push_back(result);
      cached += was_cached;
    }
    return results;
  }

 private:
  const dem::TesterRunner &runner_;
  boost::asio::thread_pool pool_;
};

}  // namespace crush::calibrate

#endif
