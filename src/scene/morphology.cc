#include "scene/morphology.h"

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"
#include "sim/urdf_loader.h"
#include "sim/ycb_object.h"

namespace orangesim::scene {
namespace fs = std::filesystem;
namespace {

// The links and joints of the shipped models (scripts/make_models.py) that a morphology changes.
constexpr const char* kPadLinks[] = {"gripper_left_finger_link", "gripper_right_finger_link"};
constexpr const char* kPalmLink = "hand_link";
// Removed in this order as fingers go: the little, the ring, the middle finger.
constexpr const char* kRemovable[] = {"little", "ring", "middle"};

int phalanges(const std::string& finger) { return finger == "thumb" ? 2 : 3; }
std::string phalanxLink(const std::string& finger, int k) {
  return fmt::format("hand_{}_{}_link", finger, k);
}

void checkRange(const char* key, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    throw Error(fmt::format("morphology {} = {} is outside [{}, {}]", key, v, lo, hi));
}

void applyGripper(const GripperMorphology& g, sim::UrdfEditor& urdf) {
  for (const char* pad : kPadLinks) {
    if (g.pad_width) urdf.resizeBox(pad, 2, *g.pad_width);
    if (g.pad_length) urdf.resizeBox(pad, 0, *g.pad_length);
  }
  if (g.stroke)
    for (const char* joint : {kLeftFingerJoint, kRightFingerJoint})
      urdf.setJointUpper(joint, *g.stroke);
}

void applyHand(const HandMorphology& h, sim::UrdfEditor& urdf) {
  for (const auto& [finger, scale] : h.phalanx_scale)
    for (int k = 1; k <= phalanges(finger); ++k) urdf.stretchLinkX(phalanxLink(finger, k), scale);
  if (h.palm_width) {
    const double old = urdf.resizeBox(kPalmLink, 2, *h.palm_width);
    for (const std::string& finger : handFingers())
      urdf.scaleJointOrigin(fmt::format("hand_{}_1_joint", finger),
                            Eigen::Vector3d(1, 1, *h.palm_width / old));
  }
  for (int k = 0; k < 5 - h.fingers; ++k) urdf.removeSubtree(phalanxLink(kRemovable[k], 1));
}

}  // namespace

void checkMorphology(const Morphology& m) {
  if (m.gripper.pad_width) checkRange("gripper.pad_width (m)", *m.gripper.pad_width, 0.005, 0.2);
  if (m.gripper.pad_length) checkRange("gripper.pad_length (m)", *m.gripper.pad_length, 0.01, 0.3);
  if (m.gripper.stroke) checkRange("gripper.stroke (m)", *m.gripper.stroke, 0.005, 0.1);
  for (const auto& [finger, scale] : m.hand.phalanx_scale) {
    if (std::find(handFingers().begin(), handFingers().end(), finger) == handFingers().end())
      throw Error("morphology hand.phalanx_scale: no finger '" + finger +
                  "' (thumb, index, middle, ring, little)");
    checkRange("hand.phalanx_scale", scale, 0.3, 3.0);
  }
  checkRange("hand.fingers", m.hand.fingers, 2, 5);
  if (m.hand.palm_width) checkRange("hand.palm_width (m)", *m.hand.palm_width, 0.05, 0.2);
}

namespace {

// Writes `xml` as DIR/STEM.DIGEST.urdf unless that file holds it already (shards and workers
// that make the same variant share the file; a private temporary name keeps their writes
// apart), then reads it back through loadUrdf.
std::string writeChecked(std::string xml, const std::string& dir, const std::string& stem,
                         const std::string& note) {
  const auto body = xml.find("<robot");
  if (body != std::string::npos) xml.insert(body, "<!-- " + note + " -->\n");
  const fs::path path = fs::path(dir) / fmt::format("{}.{}.urdf", stem, digestHex(xml));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the variants' folder: " + ec.message());
  if (!fs::exists(path) || readTextFile(path.string()) != xml) {
    const std::string tmp = fmt::format("{}.tmp{}", path.string(), ::getpid());
    std::ofstream out(tmp, std::ios::binary);
    out << xml;
    out.close();
    if (!out) throw Error(tmp + ": cannot write the variant");
    moveIntoPlace(tmp, path.string());
  }
  sim::loadUrdf(path.string());
  return path.string();
}

}  // namespace

bool Morphology::isDefault() const {
  bool unit_scales = true;
  for (const auto& [finger, scale] : hand.phalanx_scale) unit_scales &= scale == 1.0;
  return !gripper.pad_width && !gripper.pad_length && !gripper.stroke && unit_scales &&
         hand.fingers == 5 && !hand.palm_width;
}

std::string Morphology::describe() const {
  std::string out;
  auto add = [&](const std::string& key, double v) {
    out += fmt::format("{}{}={}", out.empty() ? "" : " ", key, v);
  };
  if (gripper.pad_width) add("gripper.pad_width", *gripper.pad_width);
  if (gripper.pad_length) add("gripper.pad_length", *gripper.pad_length);
  if (gripper.stroke) add("gripper.stroke", *gripper.stroke);
  for (const auto& [finger, scale] : hand.phalanx_scale)
    if (scale != 1.0) add("hand.phalanx_scale." + finger, scale);
  if (hand.fingers != 5) add("hand.fingers", hand.fingers);
  if (hand.palm_width) add("hand.palm_width", *hand.palm_width);
  return out;
}

const std::vector<std::string>& handFingers() {
  static const std::vector<std::string> fingers{"thumb", "index", "middle", "ring", "little"};
  return fingers;
}

void applyMorphology(const Morphology& m, sim::UrdfEditor& urdf) {
  checkMorphology(m);
  if (urdf.hasLink(kPadLinks[0])) applyGripper(m.gripper, urdf);
  if (urdf.hasLink(kPalmLink)) applyHand(m.hand, urdf);
}

std::string morphologyVariant(const std::string& urdf_path, const Morphology& m,
                              const std::string& dir) {
  if (m.isDefault()) return urdf_path;
  try {
    checkMorphology(m);
  } catch (const Error& e) {
    throw Error(urdf_path + ": " + e.what());
  }
  sim::UrdfEditor urdf = sim::UrdfEditor::fromFile(urdf_path);
  applyMorphology(m, urdf);  // the editor's errors name the file
  return writeChecked(urdf.xml(), dir, fs::path(urdf_path).stem().string(),
                      "made by orangesim from " + urdf_path + " with morphology " + m.describe());
}

std::string scaledObjectVariant(const std::string& urdf_path, double scale,
                                const std::string& dir) {
  if (scale == 1.0) return urdf_path;
  checkRange("object scale", scale, 0.2, 5.0);
  sim::UrdfEditor urdf(sim::objectUrdfText(urdf_path), urdf_path);
  const sim::UrdfFile shipped = sim::loadObjectUrdf(urdf_path);
  if (shipped.model->links_.size() != 1)
    throw Error(urdf_path + ": only an object of one link can be scaled");
  urdf.scaleLink(shipped.model->getRoot()->name, scale);
  return writeChecked(urdf.xml(), dir,
                      fmt::format("{}_scale{}", fs::path(urdf_path).stem().string(), scale),
                      fmt::format("made by orangesim from {} scaled by {}", urdf_path, scale));
}

}  // namespace orangesim::scene
