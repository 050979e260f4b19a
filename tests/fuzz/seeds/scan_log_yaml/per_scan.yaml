format: strata_scan_log
version: 1
scan_count: 1
range_sigma: 0.02
min_range: 0
max_range: 80
T_base_sensor_per_scan:
  - [0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0.3]
