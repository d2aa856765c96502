"""The vehicle contract of arc-tvc: what the simulator and the controllers share.

Pure Python and numpy (no rclpy, no messages, no numba), so that the controllers can be
installed on a car without the simulator and every layer is tested without DDS.
"""
