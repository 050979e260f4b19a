pipeline:
  map:
    resolution: 0.05
  loops:
    search_radius: 6.0
  registration:
    coarse:
      method: icp
exploration:
  utility:
    alpha: 0.55
