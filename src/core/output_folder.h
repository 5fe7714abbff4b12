// core: a command's output folder made ready before any work: created, checked writable, and,
// when it already holds something, refused unless the user asked to overwrite it (then emptied
// first, so that nothing of an earlier output is left beside the new one).
#pragma once

#include <string>

namespace orangesim {

enum class ExistingOutput { kRefuse, kOverwrite };

// Checks that `dir` can be made and written in (a folder made for the check is removed again,
// the command's writer makes it: a command that fails later leaves nothing). A folder that
// holds anything is refused with an Error naming it and `flag` (the command's overwrite option)
// under kRefuse, and emptied under kOverwrite (never the root, $HOME or a folder holding .git).
// Throws Error naming the path and the reason when it cannot be created, emptied or written.
void prepareOutputFolder(const std::string& dir, ExistingOutput existing,
                         const std::string& flag = "--overwrite");

}  // namespace orangesim
