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
  auto worker_of = [&](std::size_t k) {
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
      int status = 0;
      try {
        if (pool.init) pool.init();
        for (std::size_t k = 0; k < items.size() && status == 0; ++k) {
          if (worker_of(k) != w) continue;
          const std::string line = fmt::format("{} {}\n", items[k], work(items[k]));
          if (!writeAll(fds[1], line)) status = 1;
        }
      } catch (const std::exception& e) {
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        writeAll(fds[1], "error " + what.substr(0, 3000) + "\n");
        status = 1;
      }
      close(fds[1]);
      _exit(status);
    }
    close(fds[1]);
    reads.push_back(fds[0]);
    pids.push_back(pid);
  }
  std::string failure;
  std::vector<std::string> pending(static_cast<std::size_t>(jobs));
  std::vector<bool> open(static_cast<std::size_t>(jobs), true);
  for (int alive = jobs; alive > 0;) {
    fd_set set;
    FD_ZERO(&set);
    int top = -1;
    for (int w = 0; w < jobs; ++w)
      if (open[std::size_t(w)]) {
        FD_SET(reads[std::size_t(w)], &set);
        top = std::max(top, reads[std::size_t(w)]);
      }
    if (select(top + 1, &set, nullptr, nullptr, nullptr) < 0) {
      if (errno == EINTR) continue;
      failure = std::string("waiting for the workers: ") + std::strerror(errno);
      break;
    }
    for (int w = 0; w < jobs; ++w) {
      const std::size_t i = std::size_t(w);
      if (!open[i] || !FD_ISSET(reads[i], &set)) continue;
      char buffer[4096];
      const ssize_t n = read(reads[i], buffer, sizeof buffer);
      if (n <= 0) {
        open[i] = false;
        close(reads[i]);
        --alive;
        continue;
      }
      pending[i].append(buffer, std::size_t(n));
      for (std::size_t nl; (nl = pending[i].find('\n')) != std::string::npos;) {
        const std::string line = pending[i].substr(0, nl);
        pending[i].erase(0, nl + 1);
        if (line.rfind("error ", 0) == 0) {
          if (failure.empty()) failure = line.substr(6);
          continue;
        }
        const std::size_t space = line.find(' ');
        try {
          on_line(std::stoi(line.substr(0, space)), line.substr(space + 1));
        } catch (const std::exception& e) {
          if (failure.empty()) failure = e.what();
        }
      }
    }
  }
  for (int r = 0; r < jobs; ++r)
    if (open[std::size_t(r)]) close(reads[std::size_t(r)]);
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      failure = "a worker process ended abnormally";
  }
  if (!failure.empty()) throw Error(failure);
}

}  // namespace orangesim
