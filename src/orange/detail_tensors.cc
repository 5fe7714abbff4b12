#include "orange/detail_tensors.h"

#include "core/error.h"

namespace orangesim::orange::internal {

namespace {

// [channels, S, S] from one image per channel (copied: the tensor owns its memory).
torch::Tensor stack(const std::vector<cv::Mat>& channels) {
  std::vector<torch::Tensor> planes;
  for (const cv::Mat& m : channels) {
    if (m.type() != CV_32F || !m.isContinuous()) throw Error("maps must be continuous CV_32F");
    planes.push_back(
        torch::from_blob(const_cast<float*>(m.ptr<float>()), {m.rows, m.cols}, torch::kFloat)
            .clone());
  }
  return torch::stack(planes);
}

cv::Mat plane(const torch::Tensor& t, int index, int channel) {
  const torch::Tensor p = t.index({index, channel}).contiguous().to(torch::kFloat);
  return cv::Mat(int(p.size(0)), int(p.size(1)), CV_32F, p.data_ptr<float>()).clone();
}

}  // namespace

torch::Tensor depthBatch(const std::vector<cv::Mat>& depths) {
  std::vector<torch::Tensor> items;
  for (const cv::Mat& d : depths) items.push_back(stack({d}));
  return torch::stack(items);
}

Targets orangeTargets(const std::vector<grasp::OrangeMaps>& maps) {
  std::vector<torch::Tensor> q, c, s, w, o, g;
  for (const grasp::OrangeMaps& m : maps) {
    q.push_back(stack(m.quality));
    c.push_back(stack(m.cos2));
    s.push_back(stack(m.sin2));
    w.push_back(stack(m.width));
    o.push_back(stack(m.occupancy));
    g.push_back(stack({m.graspability}));
  }
  return {torch::stack(q), torch::stack(c), torch::stack(s),
          torch::stack(w), torch::stack(o), torch::stack(g)};
}

Targets ggcnnTargets(const std::vector<grasp::GgcnnMaps>& maps) {
  std::vector<torch::Tensor> q, c, s, w;
  for (const grasp::GgcnnMaps& m : maps) {
    q.push_back(stack({m.quality}));
    c.push_back(stack({m.cos2}));
    s.push_back(stack({m.sin2}));
    w.push_back(stack({m.width}));
  }
  return {torch::stack(q), torch::stack(c), torch::stack(s), torch::stack(w), {}, {}};
}

grasp::OrangeMaps orangeMaps(const HeadOutputs& out, int index) {
  torch::NoGradGuard no_grad;
  grasp::OrangeMaps m;
  const torch::Tensor occupancy = torch::sigmoid(out.orientation);
  for (int b = 0; b < int(out.quality.size(1)); ++b) {
    m.quality.push_back(plane(out.quality, index, b));
    m.cos2.push_back(plane(out.cos, index, b));
    m.sin2.push_back(plane(out.sin, index, b));
    m.width.push_back(plane(out.width, index, b));
    m.occupancy.push_back(plane(occupancy, index, b));
  }
  m.graspability = plane(torch::sigmoid(out.graspability), index, 0);
  return m;
}

grasp::GgcnnMaps ggcnnMaps(const HeadOutputs& out, int index) {
  torch::NoGradGuard no_grad;
  return {plane(out.quality, index, 0), plane(out.cos, index, 0), plane(out.sin, index, 0),
          plane(out.width, index, 0)};
}

}  // namespace orangesim::orange::internal
