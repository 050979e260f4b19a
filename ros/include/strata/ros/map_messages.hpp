#pragma once
/// @file strata's maps and decisions as ROS messages, for RViz and for other nodes.

#include <nav_msgs/Path.h>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <strata/exploration/exploration_layer.hpp>
#include <strata/exploration/viewpoint_selector.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <string>
#include <vector>

namespace strata::ros {

/// The MLS map as one point per patch at its cell centre and top, float32 fields
///   x, y, z        the patch top [m]
///   depth          its vertical extent below the top [m] (0 for a thin horizontal patch)
///   variance       of the top [m^2]
///   traversability the layer's value in [0, 1], NaN where the layer has none (vertical patches)
///   state          0 unexplored, 1 explored, 2 frontier (exploration::PatchState), NaN: no layer
///   vertical       1 for vertical patches (walls, step faces), else 0
/// `traversability` and `layer` may be null.
sensor_msgs::PointCloud2 map_cloud(const mapping::MlsMap& map,
                                   const mapping::TraversabilityMap* traversability,
                                   const exploration::ExplorationLayer* layer);

/// The patches as boxes: one CUBE_LIST of the horizontal patches coloured by state (explored
/// green, frontier orange, unexplored grey) and one of the vertical patches, each box a cell
/// wide; vertical boxes span the patch's depth (one marker per distinct depth band of 0.25 m,
/// since a CUBE_LIST has one size). Namespaces "horizontal" and "vertical".
visualization_msgs::MarkerArray map_markers(const mapping::MlsMap& map,
                                            const exploration::ExplorationLayer* layer,
                                            const std::string& frame);

/// Frontier patch tops (x, y, z, cluster).
sensor_msgs::PointCloud2 frontier_cloud(const mapping::MlsMap& map,
                                        const exploration::FrontierClusters& frontiers);

/// The evaluated candidates' sensor positions with gain, cost and utility (x, y, z, gain, cost,
/// utility, chosen).
sensor_msgs::PointCloud2 candidate_cloud(const exploration::Decision& decision);

/// A path of map-frame waypoints, each pose facing the next waypoint.
nav_msgs::Path path_message(const std::vector<Eigen::Vector3d>& waypoints);

}  // namespace strata::ros
