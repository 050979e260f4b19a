#pragma once
/// @file The outputs of build-map, each written atomically, summary.json last.

#include <strata/estimation/mapping_pipeline.hpp>
#include <strata/estimation/pose_graph_report.hpp>
#include <string>

#include "build_map/build_map_run.hpp"

namespace strata::apps {

/// Writes every output of `r` into r.options.out (map.mls, map.ply, map_height.png,
/// map_traversability.png, trajectory.tum, graph.g2o, report.html, then summary.json), filling
/// r.written, r.output_seconds, r.wall_seconds and r.peak_memory_bytes. A PNG the map is too
/// large or empty for is left out with a note.
/// @throws std::runtime_error when a file cannot be written.
void write_build_map_outputs(BuildMapResult& r, const estimation::MappingPipeline& pipeline);

/// summary.json (README "build-map" lists the keys).
std::string build_map_summary_json(const BuildMapResult& r,
                                   const estimation::PoseGraphReport& report);

}  // namespace strata::apps
