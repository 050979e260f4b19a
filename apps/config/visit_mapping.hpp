#pragma once
/// @file Configuration fields of mapping/'s parameter structs (see visitor.hpp).

#include <strata/mapping/insert_scan.hpp>
#include <strata/mapping/mls_params.hpp>
#include <strata/mapping/traversability.hpp>

#include "visitor.hpp"

namespace strata::apps::config {

void visit(Visitor& v, mapping::MlsParams& p);
void visit(Visitor& v, mapping::SensorNoise& p);
void visit(Visitor& v, mapping::InsertParams& p);
void visit(Visitor& v, mapping::TraversabilityParams& p);

}  // namespace strata::apps::config
