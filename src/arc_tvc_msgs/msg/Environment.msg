# The road's grade and bank along ground X and the wind the plant applies (docs/plant.md,
# "Environment"), as a scenario's environment: mapping sets them at the start.
# header.stamp: the simulation time [s] from which it applies (the plant applies it from its
# first tick stamped at or after it); header.frame_id: map.
std_msgs/Header header

# Road slope along ground +X [rad], positive uphill toward +X, at the ground X points grade_x
# [m] (increasing; linear between them, constant beyond the ends). Empty: level.
float64[] grade_x
float64[] grade

# Road cross-slope along ground +Y [rad], positive with the +Y side higher, at bank_x [m].
# Empty: level.
float64[] bank_x
float64[] bank

# Air velocity over the ground in map axes [m/s]; z is ignored (must be 0).
geometry_msgs/Vector3 wind
