#include "ros_nodes/ros_params.hpp"

#include <ros/ros.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "config/yaml_config.hpp"

namespace strata::apps {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string xmlrpc_to_yaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v) ? "true" : "false";
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      const double d = static_cast<double>(v);
      if (std::isnan(d)) return ".nan";
      if (std::isinf(d)) return d > 0 ? ".inf" : "-.inf";
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", d);
      return buf;
    }
    case XmlRpc::XmlRpcValue::TypeString:
      return quoted(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      std::string s = "[";
      for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + xmlrpc_to_yaml(v[i]);
      return s + "]";
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      std::string s = "{";
      bool first = true;
      for (auto& [key, member] : v) {
        s += (first ? "" : ", ") + quoted(key) + ": " + xmlrpc_to_yaml(member);
        first = false;
      }
      return s + "}";
    }
    default:
      throw config::ConfigError("ROS parameter of a type YAML has no value for (date or binary)");
  }
}

config::KeySet apply_ros_params(::ros::NodeHandle& pnh, const std::set<std::string>& node_keys,
                                config::StackConfig& config) {
  static const std::set<std::string> sections{"pipeline", "planner", "exploration", "loop", "sim"};
  std::vector<std::string> names;
  pnh.getParamNames(names);
  const std::string prefix = pnh.getNamespace() + "/";
  std::set<std::string> seen;
  config::KeySet given;
  for (const std::string& full : names) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string key =
        full.substr(prefix.size(), full.find('/', prefix.size()) - prefix.size());
    if (!seen.insert(key).second) continue;
    if (node_keys.count(key)) continue;
    if (!sections.count(key)) {
      throw config::ConfigError("ROS parameter " + prefix + key +
                                ": unknown (a node parameter or one of pipeline, planner, "
                                "exploration, loop, sim)");
    }
    XmlRpc::XmlRpcValue value;
    pnh.getParam(key, value);
    const std::string yaml = "{" + key + ": " + xmlrpc_to_yaml(value) + "}";
    config::apply_yaml(
        yaml, "ROS parameter " + prefix + key,
        [&](config::Visitor& visitor) { config::visit(visitor, config); }, true, &given);
  }
  return given;
}

}  // namespace strata::apps
