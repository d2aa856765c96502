from tf2_msgs.action._lookup_transform import LookupTransform  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_GetResult_Event  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_GetResult_Request  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_GetResult_Response  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_SendGoal_Event  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_SendGoal_Request  # noqa: F401
from tf2_msgs.action._lookup_transform import LookupTransform_SendGoal_Response  # noqa: F401
