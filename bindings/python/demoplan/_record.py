"""Record: the binding's small immutable result classes (KeyPose, Contact, JointInfo...).

They behave like frozen dataclasses (keyword or positional construction, equality by
fields, a readable repr, ``_asdict()``), written out here because the ``dataclasses``
module (with ``inspect`` and ``typing`` behind it) and the code it generates per class
were a fifth of ``import demoplan``'s time (bench/startup.py).
"""


class Record:
    """Base of a result class; a subclass names its attributes in ``__slots__``."""

    __slots__ = ()

    def __init__(self, *args, **kwargs):
        fields = self.__slots__
        if len(args) > len(fields):
            raise TypeError("%s takes %d fields, got %d" % (type(self).__name__, len(fields),
                                                           len(args)))
        values = dict(zip(fields, args))
        for name, value in kwargs.items():
            if name not in fields:
                raise TypeError("%s has no field %r" % (type(self).__name__, name))
            if name in values:
                raise TypeError("%s: field %r given twice" % (type(self).__name__, name))
            values[name] = value
        missing = [f for f in fields if f not in values]
        if missing:
            raise TypeError("%s: missing %s" % (type(self).__name__, ", ".join(missing)))
        for name in fields:
            object.__setattr__(self, name, values[name])

    def __setattr__(self, name, value):
        raise AttributeError("%s is immutable" % type(self).__name__)

    def __delattr__(self, name):
        raise AttributeError("%s is immutable" % type(self).__name__)

    def _values(self):
        return tuple(getattr(self, f) for f in self.__slots__)

    def _asdict(self):
        """The fields as a dict, in declaration order."""
        return {f: getattr(self, f) for f in self.__slots__}

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        # Field by field, so numpy arrays (whose == is element-wise) compare as a whole.
        for a, b in zip(self._values(), other._values()):
            if a is b:
                continue
            same = a == b
            if not isinstance(same, bool):
                same = bool(getattr(same, "all", lambda: same)())
            if not same:
                return False
        return True

    __hash__ = None  # fields may be arrays or lists

    def __reduce__(self):  # pickle and copy: rebuilt through __init__ (setattr is closed)
        return (type(self), self._values())

    def __repr__(self):
        return "%s(%s)" % (type(self).__name__,
                           ", ".join("%s=%r" % (f, getattr(self, f)) for f in self.__slots__))
