#pragma once
/// @file The 3D view of a map or a run: one self-contained HTML file (three.js r111 inlined, no
/// network, opens from disk) that `strata view` writes and the run report embeds.
///
/// The page draws the patches as boxes (top at the patch mean, as deep as the patch or a thin
/// slab), flat areas merged (patch_blocks.hpp); colours by height, traversability, variance or
/// exploration state (buttons); orbit, pan and zoom; a legend, a scale bar, the axes and the
/// grid's resolution. With a run: the estimated and true trajectories, the scan positions, the
/// viewpoints in order, the planned paths and a slider that replays the run decision by decision
/// (scan by scan without decisions). The page reads its URL fragment, so a link or a test can
/// open it in a given state:
///   #colour=height|traversability|variance|state  the colouring
///   &view=oblique|top                            the camera (top: from above, north up)
///   &projection=perspective|orthographic
///   &step=N                                      the replay step (0 = first decision)
///   &cut=Z                                       hide everything above height Z [m]
///   &hud=0                                       no panels (a clean picture)
///   &aa=0|1                                      multisampling off/on (default: off on
///                                                software renderers, where it costs most)
///   &timing=1                                    wait for the first frame before stamping it
/// When drawn, the page's <html> element carries data-first-frame-ms (from navigation to the
/// first frame), data-level (the level of detail shown; data-first-frame-level in the first
/// frame), data-colouring, data-step and
/// data-robot ("x,y,z" of the robot marker), and data-console-errors counts the errors reported
/// to the console.

#include <cstddef>
#include <strata/mapping/exploration_state.hpp>
#include <strata/mapping/mls_map.hpp>
#include <strata/mapping/traversability.hpp>
#include <strata/viewer/patch_blocks.hpp>
#include <strata/viewer/run_folder.hpp>
#include <string>

namespace strata::viewer {

struct ViewParams {
  BlockParams blocks;  ///< Merging of flat areas into boxes for the detailed level.
  /// Above this many detailed boxes the page also gets a coarse level (tolerances raised until at
  /// most coarse_budget boxes): it shows first and while the camera moves, the detailed level once
  /// the camera rests, so that maps of millions of patches stay interactive.
  std::size_t coarse_above = 60000;
  std::size_t coarse_budget = 30000;  ///< Most boxes of the coarse level (a goal, see above).
  mapping::TraversabilityParams traversability;  ///< When the content brings no layer.
  std::string colouring = "height";  ///< Initial: height, traversability, variance or state.
};

/// Empty when usable, otherwise a one-line description of the first bad value.
std::string validate(const ViewParams& params);

/// What the page shows.
struct ViewContent {
  const mapping::MlsMap* map = nullptr;  ///< Required.
  /// Null: computed from the map with ViewParams::traversability.
  const mapping::TraversabilityMap* traversability = nullptr;
  mapping::ExplorationStateFn state;  ///< Empty: the page offers no state colouring.
  const RunData* run = nullptr;       ///< Null: the map alone; else the run's overlays.
  std::string title;                  ///< Names the map or run (file or folder name).
};

/// The whole page.
/// @throws std::invalid_argument when content.map is null, params are invalid, or the map spans
/// more than 65535 cells in x or y.
std::string view_html(const ViewContent& content, const ViewParams& params = {});

/// Writes view_html() to `path` atomically.
void write_view(const std::string& path, const ViewContent& content, const ViewParams& params = {});

/// The view as parts of another page (what the run report embeds): `head` goes into <head>
/// (styles, the console-error capture), `body` where the view shall be (a 3D view 70% of the
/// window high, then the scripts).
struct ViewParts {
  std::string head;
  std::string body;
};
ViewParts view_parts(const ViewContent& content, const ViewParams& params = {});

}  // namespace strata::viewer
