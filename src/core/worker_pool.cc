#include "core/worker_pool.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim {
namespace {

// Writes all of `text` (a pipe may take less than asked of a long line).
bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0) return false;
    done += std::size_t(n);
  }
  return true;
}

// A worker process's life: init, its share of the items, one line each, then exit. Never
// returns.
[[noreturn]] void runWorker(const WorkerPool& pool, const std::vector<int>& items, int w, int fd,
                            const std::function<std::string(int)>& work,
                            const std::function<int(std::size_t)>& worker_of) {
  int status = 0;
  try {
    if (pool.init) pool.init();
    for (std::size_t k = 0; k < items.size() && status == 0; ++k) {
      if (worker_of(k) != w) continue;
      const std::string line = fmt::format("{} {}\n", items[k], work(items[k]));
      if (!writeAll(fd, line)) status = 1;
    }
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    writeAll(fd, "error " + what.substr(0, 3000) + "\n");
    status = 1;
  }
  close(fd);
  _exit(status);
}

// The workers' pipes, read as lines come: each goes to on_line, the first failure is kept.
class LineCollector {
 public:
  LineCollector(std::vector<int> reads, const std::function<void(int, const std::string&)>& on_line)
      : reads_(std::move(reads)),
        pending_(reads_.size()),
        open_(reads_.size(), true),
        on_line_(on_line) {}

  // Until every pipe is closed; returns the first failure ("" when none).
  std::string run() {
    for (int alive = int(reads_.size()); alive > 0;) {
      fd_set set;
      FD_ZERO(&set);
      int top = -1;
      for (std::size_t i = 0; i < reads_.size(); ++i)
        if (open_[i]) {
          FD_SET(reads_[i], &set);
          top = std::max(top, reads_[i]);
        }
      if (select(top + 1, &set, nullptr, nullptr, nullptr) < 0) {
        if (errno == EINTR) continue;
        failure_ = std::string("waiting for the workers: ") + std::strerror(errno);
        break;
      }
      for (std::size_t i = 0; i < reads_.size(); ++i)
        if (open_[i] && FD_ISSET(reads_[i], &set) && !readFrom(i)) --alive;
    }
    for (std::size_t i = 0; i < reads_.size(); ++i)
      if (open_[i]) close(reads_[i]);
    return failure_;
  }

 private:
  // Reads what pipe i has; false once it is closed.
  bool readFrom(std::size_t i) {
    char buffer[4096];
    const ssize_t n = read(reads_[i], buffer, sizeof buffer);
    if (n <= 0) {
      open_[i] = false;
      close(reads_[i]);
      return false;
    }
    pending_[i].append(buffer, std::size_t(n));
    for (std::size_t nl; (nl = pending_[i].find('\n')) != std::string::npos;) {
      const std::string line = pending_[i].substr(0, nl);
      pending_[i].erase(0, nl + 1);
      take(line);
    }
    return true;
  }

  void take(const std::string& line) {
    if (line.rfind("error ", 0) == 0) {
      if (failure_.empty()) failure_ = line.substr(6);
      return;
    }
    const std::size_t space = line.find(' ');
    try {
      on_line_(std::stoi(line.substr(0, space)), line.substr(space + 1));
    } catch (const std::exception& e) {
      if (failure_.empty()) failure_ = e.what();
    }
  }

  std::vector<int> reads_;
  std::vector<std::string> pending_;
  std::vector<bool> open_;
  const std::function<void(int, const std::string&)>& on_line_;
  std::string failure_;
};

}  // namespace

void runInWorkers(const WorkerPool& pool, const std::vector<int>& items,
                  const std::function<std::string(int)>& work,
                  const std::function<void(int, const std::string&)>& on_line) {
  const int jobs = std::max(1, std::min(pool.jobs, int(items.size())));
  if (jobs == 1) {
    if (pool.init && !items.empty()) pool.init();
    for (int item : items) on_line(item, work(item));
    return;
  }
  const std::function<int(std::size_t)> worker_of = [&](std::size_t k) {
    return pool.worker_of ? ((pool.worker_of(items[k]) % jobs) + jobs) % jobs : int(k) % jobs;
  };
  // One pipe per worker: a line longer than the pipe's atomic size could otherwise interleave
  // with another worker's.
  std::vector<int> reads;
  std::vector<pid_t> pids;
  for (int w = 0; w < jobs; ++w) {
    int fds[2];
    if (pipe(fds) != 0) throw Error("cannot make a pipe for the worker processes");
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start a worker process");
    if (pid == 0) {
      close(fds[0]);
      for (int r : reads) close(r);
      runWorker(pool, items, w, fds[1], work, worker_of);
    }
    close(fds[1]);
    reads.push_back(fds[0]);
    pids.push_back(pid);
  }
  std::string failure = LineCollector(reads, on_line).run();
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      failure = "a worker process ended abnormally";
  }
  if (!failure.empty()) throw Error(failure);
}

}  // namespace orangesim
