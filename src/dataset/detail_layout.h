// dataset (internal): where a generated dataset keeps what: which object and view each image
// index shows, the object's folder, an image's file stem, and the process that rendered. Shared
// by image generation and the generation run; not part of the library's interface.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dataset/dataset_generation.h"

namespace orangesim::dataset::internal {

inline constexpr int kYcbCount = 5;  // the YCB set's objects (objects/)

// Which object an image shows, and its view number. Procedural objects are numbered in order
// (views consecutive images of one object); the YCB set cycles through its five objects.
struct ImageSlot {
  int object = 0;  // object number (the worker it belongs to: object % jobs)
  int view = 0;
};
ImageSlot slotOf(const DatasetOptions& o, int index);
// The image's number in the sequence of every image the seed makes (index + first_object *
// views): what its random streams are drawn from, so that a set begun at another object
// (DatasetOptions::first_object) holds the images a longer set would have there.
std::uint64_t streamIndexOf(const DatasetOptions& o, int index);

// The images of the drop `index` shows (DatasetOptions::scene_views consecutive views of its
// object), in order: the first renders the candidates and executes them.
std::vector<int> sceneImagesOf(const DatasetOptions& o, int index);

struct ObjectFiles {
  std::string name, family, urdf;  // urdf: absolute
};
// The object's folder name (and file stem), as prepareObject makes it.
std::string objectNameOf(const DatasetOptions& o, int object);
// Makes (or remakes: the files are the same every time) the object's folder.
ObjectFiles prepareObject(const DatasetOptions& o, const std::string& root, int object);

// DIR/<object>/<view>_<object>: the stem of image `index`'s files.
std::string imageStem(const DatasetOptions& o, int index, const std::string& object);

// An image's record as a line of generation_log.jsonl (and its scene file's statistics).
nlohmann::json imageRecordJson(const ImageRecord& r);
ImageRecord imageRecordFromJson(const nlohmann::json& j);

// The process that made a GL context (0: none yet). A child forked after Mesa has started its
// threads would deadlock in its first draw, so workers are forked only before any rendering.
pid_t glProcess();
void markGlProcess();

}  // namespace orangesim::dataset::internal
