tmrrt:
  rp_dist: 13
merge:
  cleanup:
    enabled: false
pipeline:
  poses: estimate
