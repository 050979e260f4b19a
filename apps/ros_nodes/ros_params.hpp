#pragma once
/// @file The ROS parameter server onto strata's parameter structs: a node's private parameters
/// `~pipeline`, `~planner`, `~exploration`, `~loop` (and `~sim`) nest exactly as the YAML
/// configuration does (config/stack_config.hpp) and are loaded by the same code, so unknown
/// keys, wrong types and invalid values give the same one-line errors.

#include <xmlrpcpp/XmlRpcValue.h>

#include <set>
#include <string>

#include "config/stack_config.hpp"

namespace ros {
class NodeHandle;
}

namespace strata::apps {

/// A parameter value as YAML text (flow style), for config::apply_yaml.
std::string xmlrpc_to_yaml(XmlRpc::XmlRpcValue& value);

/// Overrides `config` with the stack sections among `private_nh`'s parameters and returns the
/// paths of the keys they gave (config::apply_yaml). Any other private parameter must be one of
/// `node_keys` (the node's own).
/// @throws config::ConfigError naming the parameter ("ROS parameter /node/loop: ...").
config::KeySet apply_ros_params(::ros::NodeHandle& private_nh,
                                const std::set<std::string>& node_keys,
                                config::StackConfig& config);

}  // namespace strata::apps
