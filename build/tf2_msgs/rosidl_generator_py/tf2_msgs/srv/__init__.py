from tf2_msgs.srv._frame_graph import FrameGraph  # noqa: F401
from tf2_msgs.srv._frame_graph import FrameGraph_Event  # noqa: F401
from tf2_msgs.srv._frame_graph import FrameGraph_Request  # noqa: F401
from tf2_msgs.srv._frame_graph import FrameGraph_Response  # noqa: F401
