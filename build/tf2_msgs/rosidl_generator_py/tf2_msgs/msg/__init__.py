from tf2_msgs.msg._tf2_error import TF2Error  # noqa: F401
from tf2_msgs.msg._tf_message import TFMessage  # noqa: F401
