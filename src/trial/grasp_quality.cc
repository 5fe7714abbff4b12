#include "trial/grasp_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "core/error.h"
#include "core/units.h"

namespace orangesim::trial {

std::vector<Wrench> contactWrenches(const std::vector<QualityContact>& contacts,
                                    const Eigen::Vector3d& centre, double torque_scale, int edges) {
  std::vector<Wrench> out;
  const double scale = torque_scale > 0 ? 1.0 / torque_scale : 1.0;
  for (const QualityContact& c : contacts) {
    const Eigen::Vector3d n = c.normal.normalized();
    // Two tangents of the contact plane.
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Eigen::Vector3d arm = c.position - centre;
    const int count = c.friction > 0 ? edges : 1;
    for (int k = 0; k < count; ++k) {
      const double a = 2 * kPi * k / count;
      const Eigen::Vector3d f =
          c.friction > 0 ? Eigen::Vector3d(n + c.friction * (std::cos(a) * t1 + std::sin(a) * t2))
                         : n;
      Wrench w;
      w << f, scale * arm.cross(f);
      out.push_back(w);
    }
  }
  return out;
}

namespace {

// The dimension of the wrenches' affine hull: qhull needs six.
int affineDimension(const std::vector<Wrench>& w) {
  if (w.size() < 7) return 0;
  Eigen::MatrixXd m(6, Eigen::Index(w.size()));
  Wrench mean = Wrench::Zero();
  for (const Wrench& x : w) mean += x;
  mean /= double(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) m.col(Eigen::Index(i)) = w[i] - mean;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) rank += s(i) > 1e-9 * std::max(1.0, s(0));
  return rank;
}

}  // namespace

GraspQuality wrenchHullQuality(const std::vector<Wrench>& wrenches) {
  GraspQuality q;
  if (affineDimension(wrenches) < 6) return q;
  std::vector<coordT> points;
  for (const Wrench& w : wrenches)
    for (int i = 0; i < 6; ++i) points.push_back(w(i));
  // qhull's messages go to a buffer, so that a failure's reason reaches the Error.
  char* text = nullptr;
  std::size_t size = 0;
  FILE* messages = open_memstream(&text, &size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages);
  char flags[] = "qhull Qt FA";
  const int status =
      qh_new_qhull(qh, 6, int(wrenches.size()), points.data(), False, flags, nullptr, messages);
  if (status == 0) {
    qh_getarea(qh, qh->facet_list);  // fills totvol
    double nearest = HUGE_VAL;
    facetT* facet;
    FORALLfacets {
      // The facet's plane: normal . x + offset = 0, the normal pointing out of the hull, so the
      // origin lies inside by -offset.
      nearest = std::min(nearest, -facet->offset);
    }
    q.epsilon = std::max(0.0, nearest);
    q.volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int long_count = 0, long_bytes = 0;
  qh_memfreeshort(qh, &long_count, &long_bytes);
  std::fclose(messages);
  const std::string message = text ? text : "";
  std::free(text);
  if (status != 0) throw Error("grasp quality: qhull failed on the wrench hull: " + message);
  return q;
}

GraspQuality graspQuality(const std::vector<QualityContact>& contacts,
                          const Eigen::Vector3d& centre, int edges) {
  double reach = 0;
  for (const QualityContact& c : contacts) reach = std::max(reach, (c.position - centre).norm());
  GraspQuality q = wrenchHullQuality(contactWrenches(contacts, centre, reach, edges));
  q.contacts = int(contacts.size());
  q.torque_scale = reach;
  return q;
}

}  // namespace orangesim::trial
