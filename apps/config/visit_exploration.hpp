#pragma once
/// @file Configuration fields of exploration/'s parameter structs (see visitor.hpp).

#include <strata/exploration/explorer.hpp>

#include "visitor.hpp"

namespace strata::apps::config {

void visit(Visitor& v, exploration::FrontierParams& p);
void visit(Visitor& v, exploration::TravelParams& p);
void visit(Visitor& v, exploration::CandidateParams& p);
void visit(Visitor& v, exploration::GainParams& p);
void visit(Visitor& v, exploration::UtilityParams& p);
void visit(Visitor& v, exploration::Region& p);
void visit(Visitor& v, exploration::ExplorationParams& p);
void visit(Visitor& v, exploration::LoopParams& p);

}  // namespace strata::apps::config
