#include <cmath>
#include <map>
#include <strata/ros/conversions.hpp>
#include <strata/ros/map_messages.hpp>
#include <strata/ros/scan_messages.hpp>

namespace strata::ros {

namespace {

float state_value(const exploration::ExplorationLayer* layer, const mapping::PatchRef& ref) {
  if (!layer) return NAN;
  const auto s = layer->state(ref);
  return s ? static_cast<float>(static_cast<int>(*s)) : NAN;
}

std_msgs::ColorRGBA colour(float r, float g, float b) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = 1.0f;
  return c;
}

}  // namespace

sensor_msgs::PointCloud2 map_cloud(const mapping::MlsMap& map,
                                   const mapping::TraversabilityMap* traversability,
                                   const exploration::ExplorationLayer* layer) {
  std::vector<float> v;
  v.reserve(map.patch_count() * 9);
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    const Eigen::Vector2d xy = map.cell_center(c);
    for (int i = 0; i < patches.size(); ++i) {
      const mapping::Patch& p = patches[i];
      const mapping::PatchRef ref{c, i};
      std::optional<float> t;
      if (traversability) t = traversability->value(ref);
      v.insert(v.end(),
               {static_cast<float>(xy.x()), static_cast<float>(xy.y()), p.mean, p.depth, p.variance,
                t ? *t : NAN, state_value(layer, ref), p.is_vertical() ? 1.0f : 0.0f});
    }
  });
  sensor_msgs::PointCloud2 cloud = make_cloud(
      {{"x"}, {"y"}, {"z"}, {"depth"}, {"variance"}, {"traversability"}, {"state"}, {"vertical"}},
      v);
  cloud.is_dense = false;  // NaN fields
  return cloud;
}

visualization_msgs::MarkerArray map_markers(const mapping::MlsMap& map,
                                            const exploration::ExplorationLayer* layer,
                                            const std::string& frame) {
  const double res = map.resolution();
  visualization_msgs::Marker horizontal;
  horizontal.header.frame_id = frame;
  horizontal.ns = "horizontal";
  horizontal.id = 0;
  horizontal.type = visualization_msgs::Marker::CUBE_LIST;
  horizontal.action = visualization_msgs::Marker::ADD;
  horizontal.pose.orientation.w = 1.0;
  horizontal.scale.x = horizontal.scale.y = res;
  horizontal.scale.z = 0.02;
  // Vertical patches grouped by depth band: band k holds depths in [0.25 k, 0.25 (k + 1)).
  std::map<int, visualization_msgs::Marker> vertical;
  map.for_each_cell([&](mapping::CellIndex c, mapping::PatchRange patches) {
    const Eigen::Vector2d xy = map.cell_center(c);
    for (int i = 0; i < patches.size(); ++i) {
      const mapping::Patch& p = patches[i];
      geometry_msgs::Point pt;
      pt.x = xy.x();
      pt.y = xy.y();
      if (!p.is_vertical()) {
        pt.z = p.mean - 0.01;
        horizontal.points.push_back(pt);
        const float s = state_value(layer, {c, i});
        horizontal.colors.push_back(s == 1.0f   ? colour(0.2f, 0.7f, 0.3f)
                                    : s == 2.0f ? colour(1.0f, 0.55f, 0.0f)
                                                : colour(0.6f, 0.6f, 0.6f));
        continue;
      }
      const int band = static_cast<int>(std::floor(p.depth / 0.25));
      visualization_msgs::Marker& m = vertical[band];
      if (m.points.empty()) {
        m.header.frame_id = frame;
        m.ns = "vertical";
        m.id = band;
        m.type = visualization_msgs::Marker::CUBE_LIST;
        m.action = visualization_msgs::Marker::ADD;
        m.pose.orientation.w = 1.0;
        m.scale.x = m.scale.y = res;
        m.scale.z = std::max(0.25 * (band + 0.5), 0.05);
        m.color = colour(0.45f, 0.5f, 0.75f);
      }
      pt.z = p.mean - 0.5 * m.scale.z;
      m.points.push_back(pt);
    }
  });
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);  // the bands of an earlier map may be gone
  out.markers.push_back(horizontal);
  for (auto& [band, m] : vertical) out.markers.push_back(m);
  return out;
}

sensor_msgs::PointCloud2 frontier_cloud(const mapping::MlsMap& map,
                                        const exploration::FrontierClusters& frontiers) {
  std::vector<float> v;
  for (std::size_t k = 0; k < frontiers.clusters.size(); ++k) {
    for (const mapping::PatchRef& ref : frontiers.clusters[k].patches) {
      const Eigen::Vector2d xy = map.cell_center(ref.cell);
      const mapping::PatchRange patches = map.patches(ref.cell);
      if (ref.index >= patches.size()) continue;
      v.insert(v.end(), {static_cast<float>(xy.x()), static_cast<float>(xy.y()),
                         patches[ref.index].mean, static_cast<float>(k)});
    }
  }
  return make_cloud({{"x"}, {"y"}, {"z"}, {"cluster"}}, v);
}

sensor_msgs::PointCloud2 candidate_cloud(const exploration::Decision& decision) {
  std::vector<float> v;
  for (std::size_t i = 0; i < decision.evaluated.size(); ++i) {
    const exploration::Evaluation& e = decision.evaluated[i];
    const Eigen::Vector3d& s = decision.candidates.candidates[e.candidate].sensor;
    v.insert(v.end(),
             {static_cast<float>(s.x()), static_cast<float>(s.y()), static_cast<float>(s.z()),
              static_cast<float>(e.gain), static_cast<float>(e.cost), static_cast<float>(e.utility),
              decision.chosen && *decision.chosen == i ? 1.0f : 0.0f});
  }
  return make_cloud({{"x"}, {"y"}, {"z"}, {"gain"}, {"cost"}, {"utility"}, {"chosen"}}, v);
}

nav_msgs::Path path_message(const std::vector<Eigen::Vector3d>& waypoints) {
  nav_msgs::Path path;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Eigen::Vector3d& p = waypoints[i];
    const Eigen::Vector3d& q = i + 1 < waypoints.size() ? waypoints[i + 1] : p;
    double yaw = 0.0;
    if (i + 1 < waypoints.size()) {
      yaw = std::atan2(q.y() - p.y(), q.x() - p.x());
    } else if (i > 0) {
      yaw = std::atan2(p.y() - waypoints[i - 1].y(), p.x() - waypoints[i - 1].x());
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = p;
    geometry_msgs::PoseStamped ps;
    ps.pose = to_pose_msg(T);
    path.poses.push_back(ps);
  }
  return path;
}

}  // namespace strata::ros
