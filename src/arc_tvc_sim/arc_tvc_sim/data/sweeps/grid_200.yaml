# A plain grid of 200 cases (4 configurations x 10 speeds x 5 friction values): the benchmark
# sweep of scripts/bench_sweep, and a quick look at the whole picture.
name: grid_200
description: 4 configurations x 10 speeds x 5 friction values on the DLC
base: dlc_140_dry
configs: [afs, afs_ac, afs_tvc, afs_tvc_ac]
grid:
  mu: [0.3, 0.5, 0.7, 0.85, 1.0]
  speed_kmh: [60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0]
