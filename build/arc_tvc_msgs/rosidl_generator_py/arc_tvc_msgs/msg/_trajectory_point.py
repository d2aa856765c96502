# generated from rosidl_generator_py/resource/_idl.py.em
# with input from arc_tvc_msgs:msg/TrajectoryPoint.idl
# generated code does not contain a copyright notice

# This is being done at the module level and not on the instance level to avoid looking
# for the same variable multiple times on each instance. This variable is not supposed to
# change during runtime so it makes sense to only look for it once.
from os import getenv

ros_python_check_fields = getenv('ROS_PYTHON_CHECK_FIELDS', default='')


# Import statements for member types

import builtins  # noqa: E402, I100

import math  # noqa: E402, I100

import rosidl_parser.definition  # noqa: E402, I100


class Metaclass_TrajectoryPoint(type):
    """Metaclass of message 'TrajectoryPoint'."""

    _CREATE_ROS_MESSAGE = None
    _CONVERT_FROM_PY = None
    _CONVERT_TO_PY = None
    _DESTROY_ROS_MESSAGE = None
    _TYPE_SUPPORT = None

    __constants = {
    }

    @classmethod
    def __import_type_support__(cls):
        try:
            from rosidl_generator_py import import_type_support
            module = import_type_support('arc_tvc_msgs')
        except ImportError:
            import logging
            import traceback
            logger = logging.getLogger(
                'arc_tvc_msgs.msg.TrajectoryPoint')
            logger.debug(
                'Failed to import needed modules for type support:\n' +
                traceback.format_exc())
        else:
            cls._CREATE_ROS_MESSAGE = module.create_ros_message_msg__msg__trajectory_point
            cls._CONVERT_FROM_PY = module.convert_from_py_msg__msg__trajectory_point
            cls._CONVERT_TO_PY = module.convert_to_py_msg__msg__trajectory_point
            cls._TYPE_SUPPORT = module.type_support_msg__msg__trajectory_point
            cls._DESTROY_ROS_MESSAGE = module.destroy_ros_message_msg__msg__trajectory_point

            from builtin_interfaces.msg import Duration
            if Duration.__class__._TYPE_SUPPORT is None:
                Duration.__class__.__import_type_support__()

            from geometry_msgs.msg import Pose
            if Pose.__class__._TYPE_SUPPORT is None:
                Pose.__class__.__import_type_support__()

    @classmethod
    def __prepare__(cls, name, bases, **kwargs):
        # list constant names here so that they appear in the help text of
        # the message class under "Data and other attributes defined here:"
        # as well as populate each message instance
        return {
        }


class TrajectoryPoint(metaclass=Metaclass_TrajectoryPoint):
    """Message class 'TrajectoryPoint'."""

    __slots__ = [
        '_time_from_start',
        '_pose',
        '_longitudinal_velocity_mps',
        '_lateral_velocity_mps',
        '_acceleration_mps2',
        '_heading_rate_rps',
        '_front_wheel_angle_rad',
        '_rear_wheel_angle_rad',
        '_check_fields',
    ]

    _fields_and_field_types = {
        'time_from_start': 'builtin_interfaces/Duration',
        'pose': 'geometry_msgs/Pose',
        'longitudinal_velocity_mps': 'float',
        'lateral_velocity_mps': 'float',
        'acceleration_mps2': 'float',
        'heading_rate_rps': 'float',
        'front_wheel_angle_rad': 'float',
        'rear_wheel_angle_rad': 'float',
    }

    # This attribute is used to store an rosidl_parser.definition variable
    # related to the data type of each of the components the message.
    SLOT_TYPES = (
        rosidl_parser.definition.NamespacedType(['builtin_interfaces', 'msg'], 'Duration'),  # noqa: E501
        rosidl_parser.definition.NamespacedType(['geometry_msgs', 'msg'], 'Pose'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
        rosidl_parser.definition.BasicType('float'),  # noqa: E501
    )

    def __init__(self, **kwargs):
        if 'check_fields' in kwargs:
            self._check_fields = kwargs['check_fields']
        else:
            self._check_fields = ros_python_check_fields == '1'
        if self._check_fields:
            assert all('_' + key in self.__slots__ for key in kwargs.keys()), \
                'Invalid arguments passed to constructor: %s' % \
                ', '.join(sorted(k for k in kwargs.keys() if '_' + k not in self.__slots__))
        from builtin_interfaces.msg import Duration
        self.time_from_start = kwargs.get('time_from_start', Duration())
        from geometry_msgs.msg import Pose
        self.pose = kwargs.get('pose', Pose())
        self.longitudinal_velocity_mps = kwargs.get('longitudinal_velocity_mps', float())
        self.lateral_velocity_mps = kwargs.get('lateral_velocity_mps', float())
        self.acceleration_mps2 = kwargs.get('acceleration_mps2', float())
        self.heading_rate_rps = kwargs.get('heading_rate_rps', float())
        self.front_wheel_angle_rad = kwargs.get('front_wheel_angle_rad', float())
        self.rear_wheel_angle_rad = kwargs.get('rear_wheel_angle_rad', float())

    def __repr__(self):
        typename = self.__class__.__module__.split('.')
        typename.pop()
        typename.append(self.__class__.__name__)
        args = []
        for s, t in zip(self.get_fields_and_field_types().keys(), self.SLOT_TYPES):
            field = getattr(self, s)
            fieldstr = repr(field)
            # We use Python array type for fields that can be directly stored
            # in them, and "normal" sequences for everything else.  If it is
            # a type that we store in an array, strip off the 'array' portion.
            if (
                isinstance(t, rosidl_parser.definition.AbstractSequence) and
                isinstance(t.value_type, rosidl_parser.definition.BasicType) and
                t.value_type.typename in ['float', 'double', 'int8', 'uint8', 'int16', 'uint16', 'int32', 'uint32', 'int64', 'uint64']
            ):
                if len(field) == 0:
                    fieldstr = '[]'
                else:
                    if self._check_fields:
                        assert fieldstr.startswith('array(')
                    prefix = "array('X', "
                    suffix = ')'
                    fieldstr = fieldstr[len(prefix):-len(suffix)]
            args.append(s + '=' + fieldstr)
        return '%s(%s)' % ('.'.join(typename), ', '.join(args))

    def __eq__(self, other):
        if not isinstance(other, self.__class__):
            return False
        if self.time_from_start != other.time_from_start:
            return False
        if self.pose != other.pose:
            return False
        if self.longitudinal_velocity_mps != other.longitudinal_velocity_mps:
            return False
        if self.lateral_velocity_mps != other.lateral_velocity_mps:
            return False
        if self.acceleration_mps2 != other.acceleration_mps2:
            return False
        if self.heading_rate_rps != other.heading_rate_rps:
            return False
        if self.front_wheel_angle_rad != other.front_wheel_angle_rad:
            return False
        if self.rear_wheel_angle_rad != other.rear_wheel_angle_rad:
            return False
        return True

    @classmethod
    def get_fields_and_field_types(cls):
        from copy import copy
        return copy(cls._fields_and_field_types)

    @builtins.property
    def time_from_start(self):
        """Message field 'time_from_start'."""
        return self._time_from_start

    @time_from_start.setter
    def time_from_start(self, value):
        if self._check_fields:
            from builtin_interfaces.msg import Duration
            assert \
                isinstance(value, Duration), \
                "The 'time_from_start' field must be a sub message of type 'Duration'"
        self._time_from_start = value

    @builtins.property
    def pose(self):
        """Message field 'pose'."""
        return self._pose

    @pose.setter
    def pose(self, value):
        if self._check_fields:
            from geometry_msgs.msg import Pose
            assert \
                isinstance(value, Pose), \
                "The 'pose' field must be a sub message of type 'Pose'"
        self._pose = value

    @builtins.property
    def longitudinal_velocity_mps(self):
        """Message field 'longitudinal_velocity_mps'."""
        return self._longitudinal_velocity_mps

    @longitudinal_velocity_mps.setter
    def longitudinal_velocity_mps(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'longitudinal_velocity_mps' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'longitudinal_velocity_mps' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._longitudinal_velocity_mps = value

    @builtins.property
    def lateral_velocity_mps(self):
        """Message field 'lateral_velocity_mps'."""
        return self._lateral_velocity_mps

    @lateral_velocity_mps.setter
    def lateral_velocity_mps(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'lateral_velocity_mps' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'lateral_velocity_mps' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._lateral_velocity_mps = value

    @builtins.property
    def acceleration_mps2(self):
        """Message field 'acceleration_mps2'."""
        return self._acceleration_mps2

    @acceleration_mps2.setter
    def acceleration_mps2(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'acceleration_mps2' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'acceleration_mps2' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._acceleration_mps2 = value

    @builtins.property
    def heading_rate_rps(self):
        """Message field 'heading_rate_rps'."""
        return self._heading_rate_rps

    @heading_rate_rps.setter
    def heading_rate_rps(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'heading_rate_rps' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'heading_rate_rps' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._heading_rate_rps = value

    @builtins.property
    def front_wheel_angle_rad(self):
        """Message field 'front_wheel_angle_rad'."""
        return self._front_wheel_angle_rad

    @front_wheel_angle_rad.setter
    def front_wheel_angle_rad(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'front_wheel_angle_rad' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'front_wheel_angle_rad' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._front_wheel_angle_rad = value

    @builtins.property
    def rear_wheel_angle_rad(self):
        """Message field 'rear_wheel_angle_rad'."""
        return self._rear_wheel_angle_rad

    @rear_wheel_angle_rad.setter
    def rear_wheel_angle_rad(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'rear_wheel_angle_rad' field must be of type 'float'"
            assert not (value < -3.402823466e+38 or value > 3.402823466e+38) or math.isinf(value), \
                "The 'rear_wheel_angle_rad' field must be a float in [-3.402823466e+38, 3.402823466e+38]"
        self._rear_wheel_angle_rad = value
