# A batch of coordinate frame transforms (the /tf and /tf_static topics).
geometry_msgs/TransformStamped[] transforms
