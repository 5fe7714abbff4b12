// The perception seam's contract (trial/perception.h), held against every proposer the project
// ships: the shipped ORANGE model, an untrained ORANGE model, a GG-CNN model, the oracle and a
// scripted one. Each gives grasps inside the view, angles in [-pi/2, pi/2), finite openings of
// 0 or more, finite scores and distinct bins; the same grasps for the same view; nothing rather
// than an error for an empty view; and an error for a depth image of the wrong type.
#include <cmath>
#include <functional>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include <torch/torch.h>

#include "core/error.h"
#include "core/units.h"
#include "grasp/synthetic_dataset.h"
#include "proposers/orange_proposer.h"
#include "proposers/recorded.h"
#include "testutil/temp_dir.h"

namespace orangesim::proposers {
namespace {

// One scene of boxes and cylinders seen from above, as a dataset image (the oracle's too).
struct SceneData {
  testing::TempDir dir;
  std::unique_ptr<grasp::Dataset> dataset;
  SceneData() {
    grasp::SynthOptions o;
    o.images = 1;
    o.image_size = 320;
    grasp::writeSyntheticDataset(dir / "s", o, false);
    dataset = std::make_unique<grasp::Dataset>(grasp::Dataset::open(dir / "s"));
  }
  trial::DepthView view() const {
    return {dataset->depth(0),
            render::Camera(render::CameraIntrinsics::fromFieldOfView(320, 320, 0.5, 0.1, 5),
                           render::lookAt({0, 0, 0.8}, {0, 0, 0})),
            dataset->samples()[0].name};
  }
};

const SceneData& scene() {
  static const SceneData s;
  return s;
}

std::shared_ptr<const orange::Model> untrained(orange::Heads heads) {
  torch::manual_seed(11);
  orange::ModelCard card;
  card.network = {orange::Backbone::kGgCnn2, heads, 3, 16};
  card.input_size = 96;
  return std::make_shared<const orange::Model>(card);
}

struct Maker {
  const char* name;
  std::function<std::unique_ptr<trial::GraspProposer>()> make;
};

const Maker kProposers[] = {
    {"ShippedModel",
     [] { return OrangeProposer::load(std::string(ORANGESIM_SOURCE_DIR) + "/models/default", 1); }},
    {"UntrainedOrange",
     [] { return std::make_unique<OrangeProposer>(untrained(orange::Heads::kOrange), "o", 1); }},
    {"Ggcnn",
     [] { return std::make_unique<OrangeProposer>(untrained(orange::Heads::kGgCnn), "g", 1); }},
    {"Oracle", [] { return std::make_unique<AnnotationProposer>(*scene().dataset); }},
    {"Scripted",
     [] {
       return std::make_unique<ScriptedProposer>(
           [](const trial::DepthView& v) {
             grasp::DecodedGrasp g;
             g.rect.center = {v.depth.rows / 2.0, v.depth.cols / 2.0};
             g.rect.angle = 0.3;
             g.rect.opening = 30;
             g.rect.jaw = 10;
             g.score = 0.7;
             g.bin = 0;
             return std::vector<grasp::DecodedGrasp>{g};
           },
           "scripted");
     }},
};

void PrintTo(const Maker& m, std::ostream* os) { *os << m.name; }

class Conformance : public ::testing::TestWithParam<Maker> {};

TEST_P(Conformance, GraspsLieInTheViewWithSaneValues) {
  const auto p = GetParam().make();
  const trial::DepthView v = scene().view();
  const std::vector<grasp::DecodedGrasp> grasps = p->propose(v);
  std::set<int> bins;
  for (const grasp::DecodedGrasp& g : grasps) {
    EXPECT_GE(g.rect.center.col, 0);
    EXPECT_LT(g.rect.center.col, v.depth.cols);
    EXPECT_GE(g.rect.center.row, 0);
    EXPECT_LT(g.rect.center.row, v.depth.rows);
    EXPECT_GE(g.rect.angle, -kPi / 2 - 1e-9);
    EXPECT_LT(g.rect.angle, kPi / 2 + 1e-9);
    EXPECT_GE(g.rect.opening, 0);  // a regressed width may be 0
    EXPECT_TRUE(std::isfinite(g.rect.opening));
    EXPECT_TRUE(std::isfinite(g.score));
    EXPECT_GE(g.bin, -1);
    if (g.bin >= 0) {
      EXPECT_TRUE(bins.insert(g.bin).second) << "bin " << g.bin << " twice";
    }
  }
  EXPECT_FALSE(p->describe().empty());
}

TEST_P(Conformance, TheSameViewGivesTheSameGrasps) {
  const auto p = GetParam().make();
  const auto a = p->propose(scene().view()), b = p->propose(scene().view());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].rect.center.row, b[i].rect.center.row);
    EXPECT_EQ(a[i].rect.center.col, b[i].rect.center.col);
    EXPECT_EQ(a[i].rect.angle, b[i].rect.angle);
    EXPECT_EQ(a[i].score, b[i].score);
  }
}

TEST_P(Conformance, AnEmptyViewIsNoErrorAndAWrongImageIsOne) {
  const auto p = GetParam().make();
  trial::DepthView v = scene().view();
  v.depth.setTo(0.0f);
  EXPECT_NO_THROW(p->propose(v));
  v.depth = cv::Mat(320, 320, CV_8U, cv::Scalar(1));
  EXPECT_THROW(p->propose(v), Error);
}

INSTANTIATE_TEST_SUITE_P(EveryProposer, Conformance, ::testing::ValuesIn(kProposers),
                         [](const ::testing::TestParamInfo<Maker>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace orangesim::proposers
