#include "core/worker_pool.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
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

// Where a worker's items come from: those worker_of assigns it, in order, or (`requests` >= 0)
// the item positions the parent writes into that pipe, one at a time, until it closes it.
class ItemSource {
 public:
  ItemSource(std::size_t count, int w, int requests,
             const std::function<int(std::size_t)>& worker_of)
      : count_(count), w_(w), requests_(requests), worker_of_(worker_of) {}

  // The next item's position in the list, or -1 when there is none.
  long next() {
    if (requests_ >= 0) {
      std::int32_t k = -1;
      std::size_t got = 0;
      while (got < sizeof k) {
        const ssize_t n = read(requests_, reinterpret_cast<char*>(&k) + got, sizeof k - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return -1;
        got += std::size_t(n);
      }
      return k;
    }
    while (static_cast<std::size_t>(k_) < count_ && worker_of_(std::size_t(k_)) != w_) ++k_;
    return static_cast<std::size_t>(k_) < count_ ? k_++ : -1;
  }

 private:
  std::size_t count_;
  int w_, requests_;
  const std::function<int(std::size_t)>& worker_of_;
  long k_ = 0;
};

// A worker process's life: init, its items, one line each, then exit. Never returns.
[[noreturn]] void runWorker(const WorkerPool& pool, const std::vector<int>& items, int fd,
                            ItemSource source, const std::function<std::string(int)>& work) {
  int status = 0;
  try {
    if (pool.init) pool.init();
    for (long k; status == 0 && (k = source.next()) >= 0;) {
      const std::string line =
          fmt::format("{} {}\n", items[std::size_t(k)], work(items[std::size_t(k)]));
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

// The workers' pipes, read as lines come: each goes to on_line, then to sent(worker), the first
// failure is kept.
class LineCollector {
 public:
  LineCollector(std::vector<int> reads, const std::function<void(int, const std::string&)>& on_line,
                std::function<void(std::size_t)> sent)
      : reads_(std::move(reads)),
        pending_(reads_.size()),
        open_(reads_.size(), true),
        on_line_(on_line),
        sent_(std::move(sent)) {}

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
      if (take(line) && sent_) sent_(i);
    }
    return true;
  }

  // False for a worker's failure (it sends nothing more).
  bool take(const std::string& line) {
    if (line.rfind("error ", 0) == 0) {
      if (failure_.empty()) failure_ = line.substr(6);
      return false;
    }
    const std::size_t space = line.find(' ');
    try {
      on_line_(std::stoi(line.substr(0, space)), line.substr(space + 1));
    } catch (const std::exception& e) {
      if (failure_.empty()) failure_ = e.what();
    }
    return true;
  }

  std::vector<int> reads_;
  std::vector<std::string> pending_;
  std::vector<bool> open_;
  const std::function<void(int, const std::string&)>& on_line_;
  std::function<void(std::size_t)> sent_;
  std::string failure_;
};

// Hands items out to workers that ask (the default WorkerPool): the next position in the list
// to worker w through its request pipe, or, when none is left, the pipe closed.
class ItemDealer {
 public:
  ItemDealer(std::size_t count, std::vector<int> requests)
      : count_(count), requests_(std::move(requests)) {}
  ~ItemDealer() {
    for (int& fd : requests_) closeRequests(fd);
  }

  void deal(std::size_t w) {
    int& fd = requests_[w];
    if (fd < 0) return;
    if (next_ >= count_) return closeRequests(fd);
    const std::int32_t k = std::int32_t(next_++);
    // 4 bytes go into a pipe at once. A worker that died leaves EPIPE (SIGPIPE is ignored
    // meanwhile), and its failure comes through its line pipe.
    if (write(fd, &k, sizeof k) != ssize_t(sizeof k)) closeRequests(fd);
  }

 private:
  static void closeRequests(int& fd) {
    if (fd >= 0) close(fd);
    fd = -1;
  }
  std::size_t count_, next_ = 0;
  std::vector<int> requests_;
};

// SIGPIPE ignored while it lives, so that a write to a worker that died gives EPIPE instead of
// killing this process; restored after, and in each worker.
class SigpipeIgnored {
 public:
  SigpipeIgnored() {
    struct sigaction ignore = {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &before_);
  }
  ~SigpipeIgnored() { restore(); }
  SigpipeIgnored(const SigpipeIgnored&) = delete;
  SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;
  void restore() const { sigaction(SIGPIPE, &before_, nullptr); }

 private:
  struct sigaction before_ = {};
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
  const bool dealt = !pool.worker_of;
  const std::function<int(std::size_t)> worker_of = [&](std::size_t k) {
    return ((pool.worker_of(items[k]) % jobs) + jobs) % jobs;
  };
  // One pipe per worker for its lines: a line longer than the pipe's atomic size could otherwise
  // interleave with another worker's. Dealt items come through a second pipe each.
  std::vector<int> reads, requests;
  std::vector<pid_t> pids;
  const SigpipeIgnored sigpipe_ignored;
  for (int w = 0; w < jobs; ++w) {
    int fds[2], asks[2] = {-1, -1};
    if (pipe(fds) != 0 || (dealt && pipe(asks) != 0))
      throw Error("cannot make a pipe for the worker processes");
    const pid_t pid = fork();
    if (pid < 0) throw Error("cannot start a worker process");
    if (pid == 0) {
      sigpipe_ignored.restore();
      close(fds[0]);
      if (dealt) close(asks[1]);
      for (int r : reads) close(r);
      for (int r : requests) close(r);
      runWorker(pool, items, fds[1], ItemSource(items.size(), w, asks[0], worker_of), work);
    }
    close(fds[1]);
    if (dealt) close(asks[0]);
    reads.push_back(fds[0]);
    requests.push_back(asks[1]);
    pids.push_back(pid);
  }
  std::string failure;
  {
    ItemDealer dealer(items.size(), dealt ? requests : std::vector<int>());
    std::function<void(std::size_t)> sent;
    if (dealt) {
      for (int w = 0; w < jobs; ++w) dealer.deal(std::size_t(w));
      sent = [&](std::size_t w) { dealer.deal(w); };
    }
    failure = LineCollector(reads, on_line, sent).run();
  }
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    if (failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      failure = "a worker process ended abnormally";
  }
  if (!failure.empty()) throw Error(failure);
}

}  // namespace orangesim
