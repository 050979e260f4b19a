format: strata_scan_log
version: 1
robot: pioneer2at
scan_count: 1
range_sigma: 0.01
min_range: 0.1
max_range: 30
T_base_sensor: [1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, 0.5]
base_height: 0.2
