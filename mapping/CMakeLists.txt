strata_add_module(mapping
  SOURCES
    src/mls_params.cpp
    src/cell_update.cpp
    src/tile.cpp
    src/mls_map.cpp
    src/map_delta.cpp
    src/cell_region.cpp
    src/insert_scan.cpp
    src/raycast.cpp
    src/raycast_grid.cpp
    src/map_range.cpp
    src/neighbours.cpp
    src/patch_index.cpp
    src/traversability.cpp
    src/map_stats.cpp
    src/map_file.cpp
    src/map_export.cpp
    src/colour_scale.cpp
    src/picture/image.cpp
    src/picture/bitmap_font.cpp
    src/picture/map_picture.cpp
  PUBLIC_DEPS strata::data Eigen3::Eigen
  PRIVATE_DEPS ZLIB::ZLIB PNG::PNG Threads::Threads
)
