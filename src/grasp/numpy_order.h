// grasp: the order in which numpy 1.24's np.argsort (its default, unstable quicksort) returns
// the indices of equal keys — for reference-code compatibility only: GG-CNN's detect_grasps takes
// the first of skimage's peak_local_max, which sorts the candidates with np.argsort(-values),
// and on a plateau of equal maxima that sort's tie order decides which pixel it is.
#pragma once

#include <cstddef>
#include <vector>

namespace orangesim::grasp {

// Indices of `keys` in ascending order of their keys, ties in the order numpy's introsort
// leaves them (median-of-three quicksort, insertion sort for 16 or fewer, heapsort past a depth
// of 2 log2 n): equal to np.argsort(keys) for float keys without NaN.
std::vector<std::size_t> numpyArgsort(const std::vector<float>& keys);

}  // namespace orangesim::grasp
