#pragma once
/// @file Reader for legacy VTK files, ASCII, DATASET POLYDATA (the libpointmatcher example clouds):
/// the POINTS block only; VERTICES, LINES, POLYGONS and attribute data are ignored.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace strata::data {

/// Reads the POINTS of a legacy ASCII VTK POLYDATA file ("# vtk DataFile Version 2.0/3.0",
/// title, ASCII, DATASET POLYDATA, POINTS <n> float|double, then 3 n numbers over any number of
/// lines). Coordinates are returned as they are in the file (metres for libpointmatcher).
/// @throws ParseError naming the file and line: wrong header, BINARY encoding, another dataset
///         type, no POINTS, a bad count or type, a malformed or non-finite number, or fewer than
///         3 n numbers.
std::vector<Eigen::Vector3f> read_vtk_points(const std::string& path);

}  // namespace strata::data
