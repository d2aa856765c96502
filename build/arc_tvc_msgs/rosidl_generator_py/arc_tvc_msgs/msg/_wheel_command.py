# generated from rosidl_generator_py/resource/_idl.py.em
# with input from arc_tvc_msgs:msg/WheelCommand.idl
# generated code does not contain a copyright notice

# This is being done at the module level and not on the instance level to avoid looking
# for the same variable multiple times on each instance. This variable is not supposed to
# change during runtime so it makes sense to only look for it once.
from os import getenv

ros_python_check_fields = getenv('ROS_PYTHON_CHECK_FIELDS', default='')


# Import statements for member types

import builtins  # noqa: E402, I100

import math  # noqa: E402, I100

# Member 'torque'
# Member 'fx'
import numpy  # noqa: E402, I100

import rosidl_parser.definition  # noqa: E402, I100


class Metaclass_WheelCommand(type):
    """Metaclass of message 'WheelCommand'."""

    _CREATE_ROS_MESSAGE = None
    _CONVERT_FROM_PY = None
    _CONVERT_TO_PY = None
    _DESTROY_ROS_MESSAGE = None
    _TYPE_SUPPORT = None

    __constants = {
        'MODE_NORMAL': 1,
        'MODE_APPROACHING': 2,
        'MODE_LIMIT': 3,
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
                'arc_tvc_msgs.msg.WheelCommand')
            logger.debug(
                'Failed to import needed modules for type support:\n' +
                traceback.format_exc())
        else:
            cls._CREATE_ROS_MESSAGE = module.create_ros_message_msg__msg__wheel_command
            cls._CONVERT_FROM_PY = module.convert_from_py_msg__msg__wheel_command
            cls._CONVERT_TO_PY = module.convert_to_py_msg__msg__wheel_command
            cls._TYPE_SUPPORT = module.type_support_msg__msg__wheel_command
            cls._DESTROY_ROS_MESSAGE = module.destroy_ros_message_msg__msg__wheel_command

            from std_msgs.msg import Header
            if Header.__class__._TYPE_SUPPORT is None:
                Header.__class__.__import_type_support__()

    @classmethod
    def __prepare__(cls, name, bases, **kwargs):
        # list constant names here so that they appear in the help text of
        # the message class under "Data and other attributes defined here:"
        # as well as populate each message instance
        return {
            'MODE_NORMAL': cls.__constants['MODE_NORMAL'],
            'MODE_APPROACHING': cls.__constants['MODE_APPROACHING'],
            'MODE_LIMIT': cls.__constants['MODE_LIMIT'],
        }

    @property
    def MODE_NORMAL(self):
        """Message constant 'MODE_NORMAL'."""
        return Metaclass_WheelCommand.__constants['MODE_NORMAL']

    @property
    def MODE_APPROACHING(self):
        """Message constant 'MODE_APPROACHING'."""
        return Metaclass_WheelCommand.__constants['MODE_APPROACHING']

    @property
    def MODE_LIMIT(self):
        """Message constant 'MODE_LIMIT'."""
        return Metaclass_WheelCommand.__constants['MODE_LIMIT']


class WheelCommand(metaclass=Metaclass_WheelCommand):
    """
    Message class 'WheelCommand'.

    Constants:
      MODE_NORMAL
      MODE_APPROACHING
      MODE_LIMIT
    """

    __slots__ = [
        '_header',
        '_torque',
        '_fx',
        '_mode',
        '_stability_index',
        '_delta_mz',
        '_mz_achieved',
        '_fx_demand',
        '_fx_achieved',
        '_saturated',
        '_failed',
        '_equality_relaxed',
        '_fallback',
        '_solver_status',
        '_check_fields',
    ]

    _fields_and_field_types = {
        'header': 'std_msgs/Header',
        'torque': 'double[4]',
        'fx': 'double[4]',
        'mode': 'uint8',
        'stability_index': 'double',
        'delta_mz': 'double',
        'mz_achieved': 'double',
        'fx_demand': 'double',
        'fx_achieved': 'double',
        'saturated': 'boolean[4]',
        'failed': 'boolean[4]',
        'equality_relaxed': 'boolean',
        'fallback': 'boolean',
        'solver_status': 'string',
    }

    # This attribute is used to store an rosidl_parser.definition variable
    # related to the data type of each of the components the message.
    SLOT_TYPES = (
        rosidl_parser.definition.NamespacedType(['std_msgs', 'msg'], 'Header'),  # noqa: E501
        rosidl_parser.definition.Array(rosidl_parser.definition.BasicType('double'), 4),  # noqa: E501
        rosidl_parser.definition.Array(rosidl_parser.definition.BasicType('double'), 4),  # noqa: E501
        rosidl_parser.definition.BasicType('uint8'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.Array(rosidl_parser.definition.BasicType('boolean'), 4),  # noqa: E501
        rosidl_parser.definition.Array(rosidl_parser.definition.BasicType('boolean'), 4),  # noqa: E501
        rosidl_parser.definition.BasicType('boolean'),  # noqa: E501
        rosidl_parser.definition.BasicType('boolean'),  # noqa: E501
        rosidl_parser.definition.UnboundedString(),  # noqa: E501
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
        from std_msgs.msg import Header
        self.header = kwargs.get('header', Header())
        if 'torque' not in kwargs:
            self.torque = numpy.zeros(4, dtype=numpy.float64)
        else:
            self.torque = kwargs.get('torque')
        if 'fx' not in kwargs:
            self.fx = numpy.zeros(4, dtype=numpy.float64)
        else:
            self.fx = kwargs.get('fx')
        self.mode = kwargs.get('mode', int())
        self.stability_index = kwargs.get('stability_index', float())
        self.delta_mz = kwargs.get('delta_mz', float())
        self.mz_achieved = kwargs.get('mz_achieved', float())
        self.fx_demand = kwargs.get('fx_demand', float())
        self.fx_achieved = kwargs.get('fx_achieved', float())
        self.saturated = kwargs.get(
            'saturated',
            [bool() for x in range(4)]
        )
        self.failed = kwargs.get(
            'failed',
            [bool() for x in range(4)]
        )
        self.equality_relaxed = kwargs.get('equality_relaxed', bool())
        self.fallback = kwargs.get('fallback', bool())
        self.solver_status = kwargs.get('solver_status', str())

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
        if self.header != other.header:
            return False
        if any(self.torque != other.torque):
            return False
        if any(self.fx != other.fx):
            return False
        if self.mode != other.mode:
            return False
        if self.stability_index != other.stability_index:
            return False
        if self.delta_mz != other.delta_mz:
            return False
        if self.mz_achieved != other.mz_achieved:
            return False
        if self.fx_demand != other.fx_demand:
            return False
        if self.fx_achieved != other.fx_achieved:
            return False
        if self.saturated != other.saturated:
            return False
        if self.failed != other.failed:
            return False
        if self.equality_relaxed != other.equality_relaxed:
            return False
        if self.fallback != other.fallback:
            return False
        if self.solver_status != other.solver_status:
            return False
        return True

    @classmethod
    def get_fields_and_field_types(cls):
        from copy import copy
        return copy(cls._fields_and_field_types)

    @builtins.property
    def header(self):
        """Message field 'header'."""
        return self._header

    @header.setter
    def header(self, value):
        if self._check_fields:
            from std_msgs.msg import Header
            assert \
                isinstance(value, Header), \
                "The 'header' field must be a sub message of type 'Header'"
        self._header = value

    @builtins.property
    def torque(self):
        """Message field 'torque'."""
        return self._torque

    @torque.setter
    def torque(self, value):
        if self._check_fields:
            if isinstance(value, numpy.ndarray):
                assert value.dtype == numpy.float64, \
                    "The 'torque' numpy.ndarray() must have the dtype of 'numpy.float64'"
                assert value.size == 4, \
                    "The 'torque' numpy.ndarray() must have a size of 4"
                self._torque = value
                return
            from collections.abc import Sequence
            from collections.abc import Set
            from collections import UserList
            from collections import UserString
            assert \
                ((isinstance(value, Sequence) or
                  isinstance(value, Set) or
                  isinstance(value, UserList)) and
                 not isinstance(value, str) and
                 not isinstance(value, UserString) and
                 len(value) == 4 and
                 all(isinstance(v, float) for v in value) and
                 all(not (val < -1.7976931348623157e+308 or val > 1.7976931348623157e+308) or math.isinf(val) for val in value)), \
                "The 'torque' field must be a set or sequence with length 4 and each value of type 'float' and each double in [-179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000, 179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000]"
        self._torque = numpy.array(value, dtype=numpy.float64)

    @builtins.property
    def fx(self):
        """Message field 'fx'."""
        return self._fx

    @fx.setter
    def fx(self, value):
        if self._check_fields:
            if isinstance(value, numpy.ndarray):
                assert value.dtype == numpy.float64, \
                    "The 'fx' numpy.ndarray() must have the dtype of 'numpy.float64'"
                assert value.size == 4, \
                    "The 'fx' numpy.ndarray() must have a size of 4"
                self._fx = value
                return
            from collections.abc import Sequence
            from collections.abc import Set
            from collections import UserList
            from collections import UserString
            assert \
                ((isinstance(value, Sequence) or
                  isinstance(value, Set) or
                  isinstance(value, UserList)) and
                 not isinstance(value, str) and
                 not isinstance(value, UserString) and
                 len(value) == 4 and
                 all(isinstance(v, float) for v in value) and
                 all(not (val < -1.7976931348623157e+308 or val > 1.7976931348623157e+308) or math.isinf(val) for val in value)), \
                "The 'fx' field must be a set or sequence with length 4 and each value of type 'float' and each double in [-179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000, 179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000]"
        self._fx = numpy.array(value, dtype=numpy.float64)

    @builtins.property
    def mode(self):
        """Message field 'mode'."""
        return self._mode

    @mode.setter
    def mode(self, value):
        if self._check_fields:
            assert \
                isinstance(value, int), \
                "The 'mode' field must be of type 'int'"
            assert value >= 0 and value < 256, \
                "The 'mode' field must be an unsigned integer in [0, 255]"
        self._mode = value

    @builtins.property
    def stability_index(self):
        """Message field 'stability_index'."""
        return self._stability_index

    @stability_index.setter
    def stability_index(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'stability_index' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'stability_index' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._stability_index = value

    @builtins.property
    def delta_mz(self):
        """Message field 'delta_mz'."""
        return self._delta_mz

    @delta_mz.setter
    def delta_mz(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'delta_mz' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'delta_mz' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._delta_mz = value

    @builtins.property
    def mz_achieved(self):
        """Message field 'mz_achieved'."""
        return self._mz_achieved

    @mz_achieved.setter
    def mz_achieved(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'mz_achieved' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'mz_achieved' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._mz_achieved = value

    @builtins.property
    def fx_demand(self):
        """Message field 'fx_demand'."""
        return self._fx_demand

    @fx_demand.setter
    def fx_demand(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'fx_demand' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'fx_demand' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._fx_demand = value

    @builtins.property
    def fx_achieved(self):
        """Message field 'fx_achieved'."""
        return self._fx_achieved

    @fx_achieved.setter
    def fx_achieved(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'fx_achieved' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'fx_achieved' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._fx_achieved = value

    @builtins.property
    def saturated(self):
        """Message field 'saturated'."""
        return self._saturated

    @saturated.setter
    def saturated(self, value):
        if self._check_fields:
            from collections.abc import Sequence
            from collections.abc import Set
            from collections import UserList
            from collections import UserString
            assert \
                ((isinstance(value, Sequence) or
                  isinstance(value, Set) or
                  isinstance(value, UserList)) and
                 not isinstance(value, str) and
                 not isinstance(value, UserString) and
                 len(value) == 4 and
                 all(isinstance(v, bool) for v in value) and
                 True), \
                "The 'saturated' field must be a set or sequence with length 4 and each value of type 'bool'"
        self._saturated = value

    @builtins.property
    def failed(self):
        """Message field 'failed'."""
        return self._failed

    @failed.setter
    def failed(self, value):
        if self._check_fields:
            from collections.abc import Sequence
            from collections.abc import Set
            from collections import UserList
            from collections import UserString
            assert \
                ((isinstance(value, Sequence) or
                  isinstance(value, Set) or
                  isinstance(value, UserList)) and
                 not isinstance(value, str) and
                 not isinstance(value, UserString) and
                 len(value) == 4 and
                 all(isinstance(v, bool) for v in value) and
                 True), \
                "The 'failed' field must be a set or sequence with length 4 and each value of type 'bool'"
        self._failed = value

    @builtins.property
    def equality_relaxed(self):
        """Message field 'equality_relaxed'."""
        return self._equality_relaxed

    @equality_relaxed.setter
    def equality_relaxed(self, value):
        if self._check_fields:
            assert \
                isinstance(value, bool), \
                "The 'equality_relaxed' field must be of type 'bool'"
        self._equality_relaxed = value

    @builtins.property
    def fallback(self):
        """Message field 'fallback'."""
        return self._fallback

    @fallback.setter
    def fallback(self, value):
        if self._check_fields:
            assert \
                isinstance(value, bool), \
                "The 'fallback' field must be of type 'bool'"
        self._fallback = value

    @builtins.property
    def solver_status(self):
        """Message field 'solver_status'."""
        return self._solver_status

    @solver_status.setter
    def solver_status(self, value):
        if self._check_fields:
            assert \
                isinstance(value, str), \
                "The 'solver_status' field must be of type 'str'"
        self._solver_status = value
