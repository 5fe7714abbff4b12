#include "dataset/detail_layout.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"

namespace orangesim::dataset::internal {
namespace {

namespace fs = std::filesystem;

const char* kYcbObjects[kYcbCount] = {"001_chips_can", "003_cracker_box", "016_pear", "025_mug",
                                      "061_foam_brick"};
pid_t g_gl_process = 0;

ObjectFamily familyOf(const DatasetOptions& o, int object) {
  return o.families[std::size_t(object) % o.families.size()];
}

}  // namespace

ImageSlot slotOf(const DatasetOptions& o, int index) {
  if (o.ycb) return {index % kYcbCount, index / kYcbCount};
  return {o.first_object + index / o.views, index % o.views};
}

std::uint64_t streamIndexOf(const DatasetOptions& o, int index) {
  return std::uint64_t(index) + std::uint64_t(o.first_object) * std::uint64_t(o.views);
}

std::vector<int> sceneImagesOf(const DatasetOptions& o, int index) {
  const ImageSlot slot = slotOf(o, index);
  const int views = o.ycb ? (o.images + kYcbCount - 1) / kYcbCount : o.views;
  std::vector<int> out;
  const int first = slot.view / o.scene_views * o.scene_views;
  for (int view = first; view < std::min(views, first + o.scene_views); ++view) {
    const int i =
        o.ycb ? view * kYcbCount + slot.object : (slot.object - o.first_object) * o.views + view;
    if (i < o.images) out.push_back(i);
  }
  return out;
}

std::string objectNameOf(const DatasetOptions& o, int object) {
  return o.ycb ? kYcbObjects[object] : objectName(familyOf(o, object), object);
}

ObjectFiles prepareObject(const DatasetOptions& o, const std::string& root, int object) {
  if (o.ycb) {
    const std::string id = objectNameOf(o, object);
    const fs::path dir = fs::path(o.out) / id;
    std::error_code ec;
    fs::copy(fs::path(root) / "objects" / id, dir,
             fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw Error(dir.string() + ": cannot copy the YCB object: " + ec.message());
    // Each YCB object is its own family, so the SGT's table is per object.
    return {id, id, (dir / (id + ".urdf")).string()};
  }
  const ObjectFamily family = familyOf(o, object);
  Rng rng = streamRng(o.seed, 2 * std::uint64_t(object));
  const ProceduralObject p = makeObject(family, object, rng, o.ranges);
  return {p.name, toString(family), writeObject(p, (fs::path(o.out) / p.name).string())};
}

std::string imageStem(const DatasetOptions& o, int index, const std::string& object) {
  return (fs::path(o.out) / object / fmt::format("{}_{}", slotOf(o, index).view, object)).string();
}

pid_t glProcess() { return g_gl_process; }
void markGlProcess() { g_gl_process = getpid(); }

}  // namespace orangesim::dataset::internal
