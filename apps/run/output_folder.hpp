#pragma once
/// @file The output folder of a run: made when missing, and never silently mixed with an
/// earlier run's files.

#include <string>
#include <vector>

namespace strata::apps {

/// Makes `dir` (and its parents) when missing. When it holds any of `outputs` (file names), that
/// is an earlier run: refused, or with `force` those files are removed, so that a run stopped
/// half-way never leaves old and new files side by side. Temporary files that a killed atomic
/// write left behind (".NAME.tmpPID") are removed either way.
/// @throws std::runtime_error (one line naming the folder and the files found) when refused or
/// when the folder cannot be made or cleared.
void prepare_output_folder(const std::string& dir, const std::vector<std::string>& outputs,
                           bool force);

}  // namespace strata::apps
