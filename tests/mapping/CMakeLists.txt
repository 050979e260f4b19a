strata_add_test_suite(mapping
  SOURCES
    cell_update_test.cpp
    insert_scan_test.cpp
    raycast_test.cpp
    raycast_grid_test.cpp
    neighbours_test.cpp
    map_file_test.cpp
    map_export_test.cpp
    traversability_test.cpp
    map_delta_test.cpp
    threedtk_map_test.cpp
    map_range_test.cpp
  DEPS strata::mapping strata::data PNG::PNG
)
