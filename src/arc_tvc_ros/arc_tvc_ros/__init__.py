"""rclpy helpers of the arc-tvc nodes (no simulator here).

Topics, QoS, parameters, monitoring, the node runtime and the one conversion layer between
messages and the core types.
"""
