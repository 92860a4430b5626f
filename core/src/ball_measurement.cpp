#include "ctab/ball_measurement.h"

#include <cmath>

namespace ctab {

std::vector<Point2> blobEdgePoints(const ClassImage& resolved, const Blob& blob) {
  const int w = resolved.width, h = resolved.height;
  // Flood-fill the components of the blob's class inside its box; keep the one of its
  // area (two blobs of one class may share a box, never a component).
  const int bw = blob.x1 - blob.x0 + 1, bh = blob.y1 - blob.y0 + 1;
  std::vector<int> component(static_cast<std::size_t>(bw) * bh, -1);
  auto local = [&](int x, int y) {
    return static_cast<std::size_t>(y - blob.y0) * bw + (x - blob.x0);
  };
  auto inBox = [&](int x, int y) {
    return x >= blob.x0 && x <= blob.x1 && y >= blob.y0 && y <= blob.y1;
  };
  std::vector<std::pair<int, int>> stack, members;
  for (int sy = blob.y0; sy <= blob.y1; ++sy)
    for (int sx = blob.x0; sx <= blob.x1; ++sx) {
      if (resolved.at(sx, sy) != blob.cls || component[local(sx, sy)] >= 0) continue;
      members.clear();
      stack.assign(1, {sx, sy});
      component[local(sx, sy)] = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        members.push_back({x, y});
        const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k)
          if (inBox(nx[k], ny[k]) && component[local(nx[k], ny[k])] < 0 &&
              resolved.at(nx[k], ny[k]) == blob.cls) {
            component[local(nx[k], ny[k])] = 1;
            stack.push_back({nx[k], ny[k]});
          }
      }
      if (members.size() != blob.area) {
        for (const auto& [x, y] : members)
          component[local(x, y)] = 0;  // another blob
        continue;
      }
      for (const auto& [x, y] : members)
        component[local(x, y)] = 2;
      std::vector<Point2> edges;
      auto isBlob = [&](int x, int y) { return inBox(x, y) && component[local(x, y)] == 2; };
      for (const auto& [x, y] : members) {
        if (x > 0 && !isBlob(x - 1, y)) edges.push_back({x - 0.5, double(y)});
        if (x < w - 1 && !isBlob(x + 1, y)) edges.push_back({x + 0.5, double(y)});
        if (y > 0 && !isBlob(x, y - 1)) edges.push_back({double(x), y - 0.5});
        if (y < h - 1 && !isBlob(x, y + 1)) edges.push_back({double(x), y + 0.5});
      }
      return edges;
    }
  return {};
}

double bearingOf(Point2 pixel, const PinholeCamera& camera) {
  return std::atan((camera.cx - pixel.x) / camera.f);
}

const char* correctionName(BallCorrection correction) {
  switch (correction) {
    case BallCorrection::None:
      return "none";
    case BallCorrection::CentreAfterFit:
      return "centre";
    case BallCorrection::EdgesBeforeFit:
      return "edges";
  }
  return "?";
}

Result<BallMeasurement> measureBall(std::vector<Point2> edges, const PinholeCamera& camera,
                                    BallCorrection correction, const RollingShutterMotion* motion,
                                    CompensationModel model) {
  if (correction != BallCorrection::None && !motion)
    return Error{"ball: a correction needs a motion"};
  if (correction == BallCorrection::EdgesBeforeFit)
    if (Status s = motion->correctAll(edges, model); !s) return s.error();
  auto circle = fitCircle(edges);
  if (!circle) return circle.error();
  BallMeasurement m;
  m.circle = circle.value();
  if (correction == BallCorrection::CentreAfterFit) {
    auto centre = motion->correct(m.circle.centre, model);
    if (!centre) return centre.error();
    m.circle.centre = centre.value();
  }
  m.bearing = bearingOf(m.circle.centre, camera);
  return m;
}

}  // namespace ctab
