#include "grasp/numpy_order.h"

#include <utility>

namespace orangesim::grasp {
namespace {

using Index = std::ptrdiff_t;

// Heapsort of idx[0..n) by keys: numpy's fallback when the quicksort's depth runs out.
void heapsortIndices(const std::vector<float>& v, std::size_t* idx, Index n) {
  std::size_t* a = idx - 1;  // 1-based heap
  auto siftDown = [&](Index i, Index size, std::size_t top) {
    for (Index j = 2 * i; j <= size;) {
      if (j < size && v[a[j]] < v[a[j + 1]]) ++j;
      if (!(v[top] < v[a[j]])) break;
      a[i] = a[j];
      i = j;
      j += j;
    }
    a[i] = top;
  };
  for (Index l = n >> 1; l > 0; --l) siftDown(l, n, a[l]);
  for (; n > 1;) {
    const std::size_t top = a[n];
    a[n] = a[1];
    --n;
    siftDown(1, n, top);
  }
}

int mostSignificantBit(std::size_t n) {
  int depth = 0;
  while (n >>= 1) ++depth;
  return depth;
}

// Median of three moved to idx[mid], then Hoare partition around it; returns the pivot's place.
Index partition(const std::vector<float>& v, std::size_t* idx, Index lo, Index hi) {
  const Index mid = lo + ((hi - lo) >> 1);
  if (v[idx[mid]] < v[idx[lo]]) std::swap(idx[mid], idx[lo]);
  if (v[idx[hi]] < v[idx[mid]]) std::swap(idx[hi], idx[mid]);
  if (v[idx[mid]] < v[idx[lo]]) std::swap(idx[mid], idx[lo]);
  const float pivot = v[idx[mid]];
  Index i = lo, j = hi - 1;
  std::swap(idx[mid], idx[j]);
  for (;;) {
    do ++i;
    while (v[idx[i]] < pivot);
    do --j;
    while (pivot < v[idx[j]]);
    if (i >= j) break;
    std::swap(idx[i], idx[j]);
  }
  std::swap(idx[i], idx[hi - 1]);
  return i;
}

void insertionSort(const std::vector<float>& v, std::size_t* idx, Index lo, Index hi) {
  for (Index i = lo + 1; i <= hi; ++i) {
    const std::size_t moving = idx[i];
    Index j = i;
    for (; j > lo && v[moving] < v[idx[j - 1]]; --j) idx[j] = idx[j - 1];
    idx[j] = moving;
  }
}

}  // namespace

std::vector<std::size_t> numpyArgsort(const std::vector<float>& keys) {
  std::vector<std::size_t> idx(keys.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  if (idx.size() < 2) return idx;
  struct Range {
    Index lo, hi;
    int depth;
  };
  std::vector<Range> stack;
  Index lo = 0, hi = Index(idx.size()) - 1;
  int depth = 2 * mostSignificantBit(idx.size());
  for (;;) {
    if (depth < 0) {
      heapsortIndices(keys, idx.data() + lo, hi - lo + 1);
    } else {
      // Partitions of more than 16 keys are split, the smaller side first, the larger kept.
      while (hi - lo > 15) {
        const Index p = partition(keys, idx.data(), lo, hi);
        if (p - lo < hi - p) {
          stack.push_back({p + 1, hi, --depth});
          hi = p - 1;
        } else {
          stack.push_back({lo, p - 1, --depth});
          lo = p + 1;
        }
      }
      insertionSort(keys, idx.data(), lo, hi);
    }
    if (stack.empty()) break;
    lo = stack.back().lo;
    hi = stack.back().hi;
    depth = stack.back().depth;
    stack.pop_back();
  }
  return idx;
}

}  // namespace orangesim::grasp
