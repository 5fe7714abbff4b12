// core: work shared out over forked worker processes. Each worker takes the items assigned to it
// and sends one line per item back through a pipe; the parent handles every line as it comes, so
// results are written as they finish. Processes, not threads: each worker has its own GL context
// and its own torch state, which neither library shares safely across threads.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace orangesim {

struct WorkerPool {
  int jobs = 1;
  // Which worker takes an item (taken modulo jobs). By default each worker takes the next item
  // in order as soon as it has sent its last one back, so that a few long items at the end do
  // not leave one worker busy while the others wait: put the longest first.
  std::function<int(int item)> worker_of;
  // Runs once in each worker before its first item (a model loaded after the fork, say).
  std::function<void()> init;
};

// Runs work(item) for every item and gives each returned line (without a newline) to
// on_line(item, line) in the calling process, in the order they finish. With jobs <= 1 (or one
// item) it runs in this process, in order. A throwing work() stops its worker; the other workers
// finish their items, and then orangesim::Error is thrown with the first failure, after every
// finished item's line has been handled. Fork before any GL context or thread pool exists in
// this process: a child cannot use the parent's.
void runInWorkers(const WorkerPool& pool, const std::vector<int>& items,
                  const std::function<std::string(int item)>& work,
                  const std::function<void(int item, const std::string& line)>& on_line);

}  // namespace orangesim
