#pragma once
// Small SDF worlds of known geometry for the simulator tests, written to a test's temp folder.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace strata::test {

inline std::string pose_xml(double x, double y, double z, double roll = 0, double pitch = 0,
                            double yaw = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "<pose>%.17g %.17g %.17g %.17g %.17g %.17g</pose>", x, y, z, roll,
                pitch, yaw);
  return buf;
}

/// A static model with one link and one collision of `geometry_xml`.
inline std::string model_xml(const std::string& name, const std::string& pose,
                             const std::string& geometry_xml) {
  return "<model name=\"" + name + "\"><static>true</static>" + pose + "<link name=\"link\">" +
         "<collision name=\"collision\"><geometry>" + geometry_xml +
         "</geometry></collision></link></model>\n";
}

inline std::string box_xml(double sx, double sy, double sz) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "<box><size>%.17g %.17g %.17g</size></box>", sx, sy, sz);
  return buf;
}

/// Axis-aligned box model from its min and max corners.
inline std::string aabb_model(const std::string& name, double x0, double y0, double z0, double x1,
                              double y1, double z1) {
  return model_xml(name, pose_xml(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)),
                   box_xml(x1 - x0, y1 - y0, z1 - z0));
}

/// Writes `models` as world file `name` under `dir` and returns its path.
inline std::string write_world(const std::filesystem::path& dir, const std::string& name,
                               const std::string& models) {
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><world name=\"test\">\n"
                   << models << "</world></sdf>\n";
  return p.string();
}

/// A closed room: inside [-3, 3] x [-2, 2] x [0, 2.5] m, walls, floor and ceiling 0.2 m thick.
inline std::string box_room_models() {
  return aabb_model("floor", -3.2, -2.2, -0.2, 3.2, 2.2, 0.0) +
         aabb_model("ceiling", -3.2, -2.2, 2.5, 3.2, 2.2, 2.7) +
         aabb_model("wall_east", 3.0, -2.2, 0.0, 3.2, 2.2, 2.5) +
         aabb_model("wall_west", -3.2, -2.2, 0.0, -3.0, 2.2, 2.5) +
         aabb_model("wall_north", -3.0, 2.0, 0.0, 3.0, 2.2, 2.5) +
         aabb_model("wall_south", -3.0, -2.2, 0.0, 3.0, -2.0, 2.5);
}

/// Two rooms side by side, 5 x 4 m and 4 x 4 m inside, walls 2.5 m high and 0.2 m thick, no
/// ceiling, joined by a door `door` m wide; the robot starts in the west room.
inline std::string two_rooms_models(double door = 1.2) {
  const double h = 0.5 * door;
  return aabb_model("floor", -2.7, -2.2, -0.2, 7.2, 2.2, 0.0) +
         aabb_model("wall_west", -2.7, -2.2, 0.0, -2.5, 2.2, 2.5) +
         aabb_model("wall_east", 7.0, -2.2, 0.0, 7.2, 2.2, 2.5) +
         aabb_model("wall_north", -2.5, 2.0, 0.0, 7.0, 2.2, 2.5) +
         aabb_model("wall_south", -2.5, -2.2, 0.0, 7.0, -2.0, 2.5) +
         aabb_model("divider_n", 2.5, h, 0.0, 2.7, 2.0, 2.5) +
         aabb_model("divider_s", 2.5, -2.0, 0.0, 2.7, -h, 2.5);
}

}  // namespace strata::test
