# generated from rosidl_generator_py/resource/_idl.py.em
# with input from arc_tvc_msgs:msg/MpcStatus.idl
# generated code does not contain a copyright notice

# This is being done at the module level and not on the instance level to avoid looking
# for the same variable multiple times on each instance. This variable is not supposed to
# change during runtime so it makes sense to only look for it once.
from os import getenv

ros_python_check_fields = getenv('ROS_PYTHON_CHECK_FIELDS', default='')


# Import statements for member types

# Member 'predicted_beta'
# Member 'predicted_r'
import array  # noqa: E402, I100

import builtins  # noqa: E402, I100

import math  # noqa: E402, I100

import rosidl_parser.definition  # noqa: E402, I100


class Metaclass_MpcStatus(type):
    """Metaclass of message 'MpcStatus'."""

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
                'arc_tvc_msgs.msg.MpcStatus')
            logger.debug(
                'Failed to import needed modules for type support:\n' +
                traceback.format_exc())
        else:
            cls._CREATE_ROS_MESSAGE = module.create_ros_message_msg__msg__mpc_status
            cls._CONVERT_FROM_PY = module.convert_from_py_msg__msg__mpc_status
            cls._CONVERT_TO_PY = module.convert_to_py_msg__msg__mpc_status
            cls._TYPE_SUPPORT = module.type_support_msg__msg__mpc_status
            cls._DESTROY_ROS_MESSAGE = module.destroy_ros_message_msg__msg__mpc_status

            from nav_msgs.msg import Path
            if Path.__class__._TYPE_SUPPORT is None:
                Path.__class__.__import_type_support__()

            from std_msgs.msg import Header
            if Header.__class__._TYPE_SUPPORT is None:
                Header.__class__.__import_type_support__()

    @classmethod
    def __prepare__(cls, name, bases, **kwargs):
        # list constant names here so that they appear in the help text of
        # the message class under "Data and other attributes defined here:"
        # as well as populate each message instance
        return {
        }


class MpcStatus(metaclass=Metaclass_MpcStatus):
    """Message class 'MpcStatus'."""

    __slots__ = [
        '_header',
        '_config',
        '_solver_status',
        '_solved',
        '_fallback',
        '_iterations',
        '_solve_time',
        '_slack',
        '_beta_bound',
        '_e_y',
        '_e_psi',
        '_predicted_path',
        '_predicted_beta',
        '_predicted_r',
        '_check_fields',
    ]

    _fields_and_field_types = {
        'header': 'std_msgs/Header',
        'config': 'string',
        'solver_status': 'string',
        'solved': 'boolean',
        'fallback': 'boolean',
        'iterations': 'int32',
        'solve_time': 'double',
        'slack': 'double',
        'beta_bound': 'double',
        'e_y': 'double',
        'e_psi': 'double',
        'predicted_path': 'nav_msgs/Path',
        'predicted_beta': 'sequence<double>',
        'predicted_r': 'sequence<double>',
    }

    # This attribute is used to store an rosidl_parser.definition variable
    # related to the data type of each of the components the message.
    SLOT_TYPES = (
        rosidl_parser.definition.NamespacedType(['std_msgs', 'msg'], 'Header'),  # noqa: E501
        rosidl_parser.definition.UnboundedString(),  # noqa: E501
        rosidl_parser.definition.UnboundedString(),  # noqa: E501
        rosidl_parser.definition.BasicType('boolean'),  # noqa: E501
        rosidl_parser.definition.BasicType('boolean'),  # noqa: E501
        rosidl_parser.definition.BasicType('int32'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.BasicType('double'),  # noqa: E501
        rosidl_parser.definition.NamespacedType(['nav_msgs', 'msg'], 'Path'),  # noqa: E501
        rosidl_parser.definition.UnboundedSequence(rosidl_parser.definition.BasicType('double')),  # noqa: E501
        rosidl_parser.definition.UnboundedSequence(rosidl_parser.definition.BasicType('double')),  # noqa: E501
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
        self.config = kwargs.get('config', str())
        self.solver_status = kwargs.get('solver_status', str())
        self.solved = kwargs.get('solved', bool())
        self.fallback = kwargs.get('fallback', bool())
        self.iterations = kwargs.get('iterations', int())
        self.solve_time = kwargs.get('solve_time', float())
        self.slack = kwargs.get('slack', float())
        self.beta_bound = kwargs.get('beta_bound', float())
        self.e_y = kwargs.get('e_y', float())
        self.e_psi = kwargs.get('e_psi', float())
        from nav_msgs.msg import Path
        self.predicted_path = kwargs.get('predicted_path', Path())
        self.predicted_beta = array.array('d', kwargs.get('predicted_beta', []))
        self.predicted_r = array.array('d', kwargs.get('predicted_r', []))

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
        if self.config != other.config:
            return False
        if self.solver_status != other.solver_status:
            return False
        if self.solved != other.solved:
            return False
        if self.fallback != other.fallback:
            return False
        if self.iterations != other.iterations:
            return False
        if self.solve_time != other.solve_time:
            return False
        if self.slack != other.slack:
            return False
        if self.beta_bound != other.beta_bound:
            return False
        if self.e_y != other.e_y:
            return False
        if self.e_psi != other.e_psi:
            return False
        if self.predicted_path != other.predicted_path:
            return False
        if self.predicted_beta != other.predicted_beta:
            return False
        if self.predicted_r != other.predicted_r:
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
    def config(self):
        """Message field 'config'."""
        return self._config

    @config.setter
    def config(self, value):
        if self._check_fields:
            assert \
                isinstance(value, str), \
                "The 'config' field must be of type 'str'"
        self._config = value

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

    @builtins.property
    def solved(self):
        """Message field 'solved'."""
        return self._solved

    @solved.setter
    def solved(self, value):
        if self._check_fields:
            assert \
                isinstance(value, bool), \
                "The 'solved' field must be of type 'bool'"
        self._solved = value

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
    def iterations(self):
        """Message field 'iterations'."""
        return self._iterations

    @iterations.setter
    def iterations(self, value):
        if self._check_fields:
            assert \
                isinstance(value, int), \
                "The 'iterations' field must be of type 'int'"
            assert value >= -2147483648 and value < 2147483648, \
                "The 'iterations' field must be an integer in [-2147483648, 2147483647]"
        self._iterations = value

    @builtins.property
    def solve_time(self):
        """Message field 'solve_time'."""
        return self._solve_time

    @solve_time.setter
    def solve_time(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'solve_time' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'solve_time' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._solve_time = value

    @builtins.property
    def slack(self):
        """Message field 'slack'."""
        return self._slack

    @slack.setter
    def slack(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'slack' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'slack' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._slack = value

    @builtins.property
    def beta_bound(self):
        """Message field 'beta_bound'."""
        return self._beta_bound

    @beta_bound.setter
    def beta_bound(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'beta_bound' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'beta_bound' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._beta_bound = value

    @builtins.property
    def e_y(self):
        """Message field 'e_y'."""
        return self._e_y

    @e_y.setter
    def e_y(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'e_y' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'e_y' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._e_y = value

    @builtins.property
    def e_psi(self):
        """Message field 'e_psi'."""
        return self._e_psi

    @e_psi.setter
    def e_psi(self, value):
        if self._check_fields:
            assert \
                isinstance(value, float), \
                "The 'e_psi' field must be of type 'float'"
            assert not (value < -1.7976931348623157e+308 or value > 1.7976931348623157e+308) or math.isinf(value), \
                "The 'e_psi' field must be a double in [-1.7976931348623157e+308, 1.7976931348623157e+308]"
        self._e_psi = value

    @builtins.property
    def predicted_path(self):
        """Message field 'predicted_path'."""
        return self._predicted_path

    @predicted_path.setter
    def predicted_path(self, value):
        if self._check_fields:
            from nav_msgs.msg import Path
            assert \
                isinstance(value, Path), \
                "The 'predicted_path' field must be a sub message of type 'Path'"
        self._predicted_path = value

    @builtins.property
    def predicted_beta(self):
        """Message field 'predicted_beta'."""
        return self._predicted_beta

    @predicted_beta.setter
    def predicted_beta(self, value):
        if self._check_fields:
            if isinstance(value, array.array):
                assert value.typecode == 'd', \
                    "The 'predicted_beta' array.array() must have the type code of 'd'"
                self._predicted_beta = value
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
                 all(isinstance(v, float) for v in value) and
                 all(not (val < -1.7976931348623157e+308 or val > 1.7976931348623157e+308) or math.isinf(val) for val in value)), \
                "The 'predicted_beta' field must be a set or sequence and each value of type 'float' and each double in [-179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000, 179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000]"
        self._predicted_beta = array.array('d', value)

    @builtins.property
    def predicted_r(self):
        """Message field 'predicted_r'."""
        return self._predicted_r

    @predicted_r.setter
    def predicted_r(self, value):
        if self._check_fields:
            if isinstance(value, array.array):
                assert value.typecode == 'd', \
                    "The 'predicted_r' array.array() must have the type code of 'd'"
                self._predicted_r = value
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
                 all(isinstance(v, float) for v in value) and
                 all(not (val < -1.7976931348623157e+308 or val > 1.7976931348623157e+308) or math.isinf(val) for val in value)), \
                "The 'predicted_r' field must be a set or sequence and each value of type 'float' and each double in [-179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000, 179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000]"
        self._predicted_r = array.array('d', value)
