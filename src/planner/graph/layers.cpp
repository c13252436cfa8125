// Purpose: Table I and ADDLAYER placement.
#include "planner/graph/layers.h"

#include <cmath>

namespace surecover {

std::vector<Layer> table_one_layers() {
  return {{3.0, 2.0}, {2.0, 1.0}, {1.5, 1.0}, {1.0, 0.5}, {0.5, 0.375}, {0.25, 0.1}};
}

std::vector<Node> place_layers(const ConfigurationSpace& cspace, const std::vector<Layer>& layers) {
  std::vector<Node> nodes;
  const double tol = cspace.tolerance();
  const auto& faces = cspace.faces();
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    const double lf = face.length();
    const Vec2 dir = face.unit();
    for (std::size_t k = 0; k < layers.size(); ++k) {
      const Layer& layer = layers[k];
      if (lf + tol < layer.length) continue;
      const double slack = std::max(lf - layer.length, 0.0);
      const long gaps = slack <= tol ? 0 : static_cast<long>(std::ceil(slack / layer.max_offset - 1e-12));
      const double o = gaps == 0 ? 0.0 : slack / static_cast<double>(gaps);
      for (long i = 0; i <= gaps; ++i) {
        const double s = static_cast<double>(i) * o;
        Node n;
        n.p = face.a + s * dir;
        n.q = i == gaps ? face.b : Vec2(face.a + std::min(s + layer.length, lf) * dir);
        n.face = static_cast<int>(f);
        n.layer = static_cast<int>(k);
        n.start = s;
        n.length = (n.q - n.p).norm();
        nodes.push_back(n);
      }
    }
  }
  return nodes;
}

}  // namespace surecover
