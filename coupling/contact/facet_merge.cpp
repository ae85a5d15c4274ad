// Facet-edge policy of mesh walls (facet_merge.h).
#include "contact/facet_merge.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "physics/constants.h"

namespace erodem::contact {

double merge_cosine(double merge_angle_deg) {
  return std::cos(merge_angle_deg * physics::kPi / 180.0);
}

bool deeper_first(const FacetContact& a, const FacetContact& b) {
  if (a.overlap != b.overlap) return a.overlap > b.overlap;
  return a.triangle < b.triangle;
}

void merge_facet_contacts(const std::vector<FacetContact>& candidates, double cos_merge,
                          std::vector<int>& resolved_as) {
  const int n = static_cast<int>(candidates.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return deeper_first(candidates[a], candidates[b]); });
  resolved_as.assign(n, -1);
  std::vector<int> resolved; // in depth order
  for (int i : order) {
    for (int r : resolved) {
      if (physics::dot(candidates[i].normal, candidates[r].normal) >= cos_merge) {
        resolved_as[i] = r;
        break;
      }
    }
    if (resolved_as[i] < 0) {
      resolved_as[i] = i;
      resolved.push_back(i);
    }
  }
}

std::vector<int> resolved_contacts(const std::vector<FacetContact>& candidates, double cos_merge) {
  std::vector<int> resolved_as;
  merge_facet_contacts(candidates, cos_merge, resolved_as);
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(candidates.size()); ++i)
    if (resolved_as[i] == i) out.push_back(i);
  std::sort(out.begin(), out.end(),
            [&](int a, int b) { return deeper_first(candidates[a], candidates[b]); });
  return out;
}

int continued_contact(const Vec3& normal, const std::vector<Vec3>& previous_normals,
                      const std::vector<bool>& available, double cos_merge) {
  int best = -1;
  double best_dot = cos_merge;
  for (int k = 0; k < static_cast<int>(previous_normals.size()); ++k) {
    if (!available[k]) continue;
    const double d = physics::dot(normal, previous_normals[k]);
    if (d >= best_dot) {
      best = k;
      best_dot = d;
    }
  }
  return best;
}

} // namespace erodem::contact
