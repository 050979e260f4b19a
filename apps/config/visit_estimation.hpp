#pragma once
/// @file Configuration fields of estimation/'s parameter structs (see visitor.hpp).

#include <strata/estimation/mcl.hpp>
#include <strata/estimation/pipeline_params.hpp>
#include <strata/estimation/pose_graph_solver.hpp>
#include <strata/estimation/preprocess.hpp>
#include <strata/estimation/registration_params.hpp>

#include "visitor.hpp"

namespace strata::apps::config {

void visit(Visitor& v, estimation::PreprocessParams& p);
void visit(Visitor& v, estimation::CoarseParams& p);
void visit(Visitor& v, estimation::RefineParams& p);
void visit(Visitor& v, estimation::RegistrationParams& p);
void visit(Visitor& v, estimation::OdometryNoise& p);
void visit(Visitor& v, estimation::MclParams& p);
void visit(Visitor& v, estimation::PoseGraphSolveParams& p);
void visit(Visitor& v, estimation::AcceptanceParams& p);
void visit(Visitor& v, estimation::LoopClosureParams& p);
void visit(Visitor& v, estimation::OdometryEdgeNoise& p);
void visit(Visitor& v, estimation::MetascanParams& p);
void visit(Visitor& v, estimation::MappingPipelineParams& p);

}  // namespace strata::apps::config
