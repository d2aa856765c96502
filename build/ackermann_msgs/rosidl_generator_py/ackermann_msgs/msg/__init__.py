from ackermann_msgs.msg._ackermann_drive import AckermannDrive  # noqa: F401
from ackermann_msgs.msg._ackermann_drive_stamped import AckermannDriveStamped  # noqa: F401
