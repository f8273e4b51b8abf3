"""The one Python layer of every robot family (docs/python.md, "Adding a robot family").

A family is a subclass of :class:`Robot` that names its C++ class (``_core``), its options
and their defaults, which options each kind of method takes (``_roles``), its deprecated
spellings, and a table of its own methods. Every method of the shared API (``SHARED``) and of
the family's table is generated here once, with its real signature (``inspect.signature``
works), a docstring with shapes and units, and keyword checking: a wrong keyword raises
TypeError naming it and the closest valid one; an old spelling still works for one release
with a DeprecationWarning naming the new one. The C++ side (python/src/family.hpp) is generic
in the same way, so a family's code is only what is its own.
"""
from __future__ import annotations

import difflib
import functools
import inspect
import json
import warnings
from typing import TYPE_CHECKING, Any, Callable, Dict, Mapping, Optional, Sequence, Tuple

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

_MISSING = inspect.Parameter.empty

# The shared API: (name, inputs, role, what it returns). Inputs are states of width 3, one
# state (3,) or N states (N, 3); a trailing "?" marks an optional input (zeros when omitted).
# The role says which of the family's options the method takes (Robot._roles).
SHARED: Tuple[Tuple[str, Tuple[str, ...], str, str], ...] = (
    ("inverse_kinematics", ("p",), "kin", "theta {joint}: joint coordinates of task poses p"),
    ("forward_kinematics", ("theta",), "jkin", "p {task}: task poses of joint coordinates theta"),
    ("joint_velocity", ("p", "pd"), "kin", "thetad {joint}/s: joint rates of task rates pd at p"),
    ("joint_acceleration", ("p", "pd", "pdd"), "kin", "thetadd {joint}/s^2: joint accelerations of a task state"),
    ("platform_motion", ("theta", "thetad", "thetadd"), "jkin",
     "(p, pd, pdd) {task}, /s, /s^2: the task state of joint states"),
    ("inverse_dynamics", ("p", "pd", "pdd"), "dyn", "tau {effort}: actuator efforts for task states"),
    ("power", ("p", "pd", "pdd"), "dyn", "tau_i thetad_i [W]: power of each actuator along task states"),
    ("energies", ("p", "pd"), "energy", "(T, V) [J]: kinetic and potential energy of task states, each () or (N,)"),
    ("inverse_dynamics_joint", ("theta", "thetad", "thetadd"), "jdyn",
     "tau {effort}: actuator efforts for joint states, tau = M thetadd + h"),
    ("forward_dynamics", ("theta", "thetad", "tau"), "jdyn",
     "thetadd {joint}/s^2: joint accelerations under efforts tau, M^-1 (tau - h)"),
    ("mass_matrix", ("theta",), "jdyn", "M (3, 3) or (N, 3, 3) {mass}: joint-space mass matrix"),
    ("bias", ("theta", "thetad"), "jdyn", "h {effort}: Coriolis, centrifugal and gravity efforts, tau - M thetadd"),
    ("gravity_torques", ("theta",), "jdyn", "tau_g {effort}: efforts holding the robot at rest at theta"),
    ("energies_joint", ("theta", "thetad"), "jenergy",
     "(T, V) [J]: kinetic and potential energy of joint states, each () or (N,)"),
    ("inverse_dynamics_derivatives", ("p", "pd", "pdd"), "dyn",
     "(dtau/dp, dtau/dpd, dtau/dpdd), each (3, 3) or (N, 3, 3): exact (dual numbers through the kernels)"),
    ("inverse_dynamics_joint_derivatives", ("theta", "thetad", "thetadd"), "jdyn",
     "(dtau/dtheta, dtau/dthetad, dtau/dthetadd = M), each (3, 3) or (N, 3, 3): exact"),
    ("forward_dynamics_derivatives", ("theta", "thetad", "tau"), "jdyn",
     "(dthetadd/dtheta, dthetadd/dthetad, dthetadd/dtau = M^-1), each (3, 3) or (N, 3, 3): exact"),
    ("coriolis_matrix", ("theta", "thetad"), "jdyn",
     "C (3, 3) or (N, 3, 3): Coriolis matrix of Christoffel symbols, C thetad = h - g, Mdot - 2C skew"),
    ("regressor", ("p", "pd", "pdd"), "ident",
     "Y (3, P) or (N, 3, P): tau = Y pi at task states, pi = robot.parameters() (docs/identification.md)"),
    ("regressor_joint", ("theta", "thetad", "thetadd"), "jident",
     "Y (3, P) or (N, 3, P): tau = Y pi at joint states (what measured data gives)"),
)

# Options each role adds to a joint-side role: the same as its task-side twin plus the seed.
_JOINT_OF = {"jkin": "kin", "jdyn": "dyn", "jenergy": "energy", "jident": "ident"}


# Words users reach for, and the argument each means (used only to suggest a keyword).
_SYNONYMS = {
    "pos": "p", "position": "p", "x": "p", "vel": "pd", "velocity": "pd", "v": "pd", "xd": "pd",
    "acc": "pdd", "accel": "pdd", "acceleration": "pdd", "a": "pdd", "xdd": "pdd",
    "q": "theta", "angles": "theta", "qd": "thetad", "dq": "thetad", "qdd": "thetadd", "ddq": "thetadd",
    "torque": "tau", "torques": "tau", "effort": "tau", "efforts": "tau", "u": "tau",
    "mass": "mP", "payload": "mP", "gravity": "g",
}


def _suggest(name: str, valid: Sequence[str], missing: Sequence[str] = ()) -> str:
    """The closest valid keyword: a synonym, a near spelling, or else the required argument
    this keyword most likely stands for (the first still missing)."""
    near = [_SYNONYMS[name]] if _SYNONYMS.get(name) in valid else difflib.get_close_matches(name, list(valid), 1, 0.5)
    if not near and missing:
        near = [missing[0]]
    if near:
        return f"; did you mean {near[0]!r}?"
    return "; valid: " + ", ".join(repr(v) for v in valid)


def bind(label: str, sig: inspect.Signature, aliases: Mapping[str, str], args: Sequence[Any],
         kwargs: Dict[str, Any]) -> inspect.BoundArguments:
    """sig.bind(*args, **kwargs), or a TypeError that names the bad or missing argument and
    the closest valid keyword; an old keyword in `aliases` (old -> new) is renamed with a
    DeprecationWarning naming the new one."""
    try:
        return sig.bind(*args, **kwargs)
    except TypeError as error:
        names = [n for n in sig.parameters if n != "self"]
        params = list(sig.parameters.values())
        missing = [q.name for q in params[len(args):] if q.default is q.empty and q.name not in kwargs
                   and q.kind in (q.POSITIONAL_OR_KEYWORD, q.KEYWORD_ONLY)]
        renamed: Dict[str, Any] = {}
        unknown = [k for k in kwargs if k not in sig.parameters and k not in aliases]
        for key in list(kwargs):
            if key in sig.parameters:
                continue
            if key not in aliases:
                hint = _suggest(key, names, missing[unknown.index(key):])
                raise TypeError(f"{label}: unexpected keyword argument {key!r}{hint}") from None
            new = aliases[key]
            warnings.warn(f"{label}: keyword {key!r} is deprecated, use {new!r}", DeprecationWarning, stacklevel=3)
            if new in kwargs or new in renamed:
                raise TypeError(f"{label}: {key!r} and {new!r} are the same argument; give one") from None
            renamed[new] = kwargs.pop(key)
        if not renamed:
            raise TypeError(f"{label}: {error}") from None
        return bind(label, sig, aliases, args, {**kwargs, **renamed})


def checked(owner: str, aliases: Mapping[str, str]) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Keyword checking (bind above) for a hand-written function, keeping its signature."""

    def wrap(fn: Callable[..., Any]) -> Callable[..., Any]:
        sig = inspect.signature(fn)
        label = owner if fn.__name__ == "__init__" else f"{owner}.{fn.__name__}"

        @functools.wraps(fn)
        def call(*args: Any, **kwargs: Any) -> Any:
            b = bind(label, sig, aliases, args, kwargs)
            return fn(*b.args, **b.kwargs)

        return call

    return wrap


def deprecated(owner: str, old: str, new: str, fn: Callable[..., Any]) -> Callable[..., Any]:
    """`old` kept for one release: warns, naming `new`, then calls fn."""

    @functools.wraps(fn)
    def call(*args: Any, **kwargs: Any) -> Any:
        warnings.warn(f"{owner}.{old} is deprecated, use {owner}.{new}", DeprecationWarning, stacklevel=2)
        return fn(*args, **kwargs)

    call.__name__ = old
    return call


def _json(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    return value


class Robot:
    """Base of every robot family: what they share is generated from SHARED and the family's
    own table; a family class sets the attributes below and writes its constructor."""

    _core: Any = None                      # the C++ class of pardyn._core
    _defaults: Dict[str, Any] = {}         # every option and its default
    _fastest_method: Optional[str] = None  # the formulation time_optimal picks without method= (None: the default)
    _roles: Dict[str, Tuple[str, ...]] = {}  # role -> the options its methods take
    _aliases: Dict[str, str] = {}          # deprecated keyword -> new keyword (methods)
    _init_aliases: Dict[str, str] = {}     # deprecated constructor keyword -> new
    _own: Tuple[Tuple[str, Tuple[str, ...], str, str], ...] = ()  # the family's own methods
    _units: Dict[str, str] = {}            # task, joint, effort, mass: units for the docstrings
    _array_params: Tuple[str, ...] = ()    # parameters returned as arrays by their properties

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls._core is None:
            return
        cls.__init__ = checked(cls.__name__, cls._init_aliases)(cls.__init__)  # type: ignore[method-assign]
        for name, inputs, role, returns in SHARED + cls._own:
            if name not in cls.__dict__:
                setattr(cls, name, _make_method(cls, name, inputs, role, returns))

    # --- construction, parameters, copies
    @classmethod
    def _wrap(cls, core: Any) -> "Robot":
        robot = cls.__new__(cls)
        robot._set(core)
        return robot

    def _set(self, core: Any) -> None:
        self._c = core
        self._params = core.to_dict()

    def to_dict(self) -> Dict[str, Any]:
        """The parameters as a dict of the constructor's keywords, JSON-serializable:
        ``type(robot)(**robot.to_dict())`` is the same robot, ``json.dumps`` works."""
        return {k: _json(v) for k, v in self._params.items()}

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    def with_payload(self, mass: float) -> "Robot":
        """A copy with a point mass `mass` [kg] added at the platform's (tool's) centre of mass."""
        if isinstance(mass, bool) or not isinstance(mass, (int, float, np.floating, np.integer)):
            raise TypeError(f"with_payload: mass must be a number, got {mass!r}")
        mass = float(mass)
        if not np.isfinite(mass):
            raise ValueError(f"with_payload: mass must be finite, got {mass}")
        if mass < 0:
            raise ValueError(f"with_payload: mass must be >= 0, got {mass}")
        return type(self)._wrap(self._c.with_payload(mass))

    # --- identification (issue 14): the standard parameter vector pi with tau = Y pi
    def _ident_options(self, fn: str, options: Dict[str, Any]) -> Dict[str, Any]:
        valid = tuple(self._roles.get("ident", ()))
        for key in options:
            if key not in valid:
                raise TypeError(f"{type(self).__name__}.{fn}: unexpected keyword argument {key!r}"
                                f"{_suggest(key, valid) if valid else '; it takes none'}")
        return {o: options.get(o, self._defaults[o]) for o in valid}

    def parameter_names(self, **options: Any) -> list:
        """Names of the standard parameters, in the order of parameters() and of Y's columns."""
        return list(self._c.identification(self._ident_options("parameter_names", options))[0])

    def parameter_units(self, **options: Any) -> list:
        """SI units of the standard parameters."""
        return list(self._c.identification(self._ident_options("parameter_units", options))[1])

    def parameters(self, **options: Any) -> "NDArray[Any]":
        """The standard parameters pi (P,) of this robot (every leg alike, friction zero):
        robot.inverse_dynamics(...) == robot.regressor(...) @ pi."""
        values = self._c.identification(self._ident_options("parameters", options))[2]
        if values is None:
            raise ValueError(f"{type(self).__name__}.parameters: the standard parameters of this robot "
                             "overflow double (products such as m c^2 of its masses and lengths)")
        return values

    def with_parameters(self, pi: "ArrayLike", **options: Any) -> "Robot":
        """A robot carrying the standard parameters pi; ValueError naming the parameters that
        do not map onto the model (legs that differ, friction, a negative mass)."""
        return type(self)._wrap(self._c.with_parameters(pi, self._ident_options("with_parameters", options)))

    def __reduce__(self) -> Tuple[Any, Tuple[Any, ...]]:
        return (_rebuild, (type(self), self.to_dict()))

    def __repr__(self) -> str:
        body = ", ".join(f"{k}={_json(v)!r}" for k, v in self._params.items())
        return f"{type(self).__name__}({body})"

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and self.to_dict() == other.to_dict()  # type: ignore[attr-defined]

    __hash__ = None  # type: ignore[assignment]

    if TYPE_CHECKING:  # the generated shared API, as type checkers and IDEs see it (tests/python/test_typing.py)
        def inverse_kinematics(self, p: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def forward_kinematics(self, theta: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def joint_velocity(self, p: ArrayLike, pd: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def joint_acceleration(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def platform_motion(self, theta: ArrayLike, thetad: ArrayLike, thetadd: ArrayLike,
                            **options: Any) -> Tuple[NDArray[Any], NDArray[Any], NDArray[Any]]: ...
        def inverse_dynamics(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def power(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def energies(self, p: ArrayLike, pd: ArrayLike, **options: Any) -> Tuple[NDArray[Any], NDArray[Any]]: ...
        def inverse_dynamics_joint(self, theta: ArrayLike, thetad: ArrayLike, thetadd: ArrayLike,
                                   **options: Any) -> NDArray[Any]: ...
        def forward_dynamics(self, theta: ArrayLike, thetad: ArrayLike, tau: ArrayLike,
                             **options: Any) -> NDArray[Any]: ...
        def mass_matrix(self, theta: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def bias(self, theta: ArrayLike, thetad: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def gravity_torques(self, theta: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def energies_joint(self, theta: ArrayLike, thetad: ArrayLike,
                           **options: Any) -> Tuple[NDArray[Any], NDArray[Any]]: ...
        def singularity_measures(self, state: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def jacobian(self, state: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def inverse_dynamics_derivatives(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike,
                                         **options: Any) -> Tuple[NDArray[Any], NDArray[Any], NDArray[Any]]: ...
        def inverse_dynamics_joint_derivatives(self, theta: ArrayLike, thetad: ArrayLike, thetadd: ArrayLike,
                                               **options: Any) -> Tuple[NDArray[Any], NDArray[Any], NDArray[Any]]: ...
        def forward_dynamics_derivatives(self, theta: ArrayLike, thetad: ArrayLike, tau: ArrayLike,
                                         **options: Any) -> Tuple[NDArray[Any], NDArray[Any], NDArray[Any]]: ...
        def coriolis_matrix(self, theta: ArrayLike, thetad: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def regressor(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike, **options: Any) -> NDArray[Any]: ...
        def regressor_joint(self, theta: ArrayLike, thetad: ArrayLike, thetadd: ArrayLike,
                            **options: Any) -> NDArray[Any]: ...
        def lagrange_multipliers(self, p: ArrayLike, pd: ArrayLike, pdd: ArrayLike, **options: Any) -> Any: ...

    def _param(self, name: str) -> Any:
        v = self._params[name]
        return np.array(v, dtype=float) if name in self._array_params else v


def _rebuild(cls: type, params: Dict[str, Any]) -> Robot:
    return cls(**params)


def _make_method(cls: type, name: str, inputs: Tuple[str, ...], role: str, returns: str) -> Callable[..., Any]:
    """One generated method: inputs positional (or by keyword), the role's options keyword-only."""
    task_role = _JOINT_OF.get(role, role)
    options = tuple(cls._roles.get(role, cls._roles.get(task_role, ())))
    required = [i for i in inputs if not i.endswith("?")]
    optional = [i[:-1] for i in inputs if i.endswith("?")]
    params = [inspect.Parameter("self", inspect.Parameter.POSITIONAL_OR_KEYWORD)]
    params += [inspect.Parameter(i, inspect.Parameter.POSITIONAL_OR_KEYWORD, annotation="ArrayLike") for i in required]
    params += [inspect.Parameter(i, inspect.Parameter.POSITIONAL_OR_KEYWORD, default=None,
                                 annotation="ArrayLike | None") for i in optional]
    params += [inspect.Parameter(o, inspect.Parameter.KEYWORD_ONLY, default=cls._defaults[o]) for o in options]
    sig = inspect.Signature(params)
    names = [i.rstrip("?") for i in inputs]

    label = f"{cls.__name__}.{name}"
    aliases = cls._aliases

    def method(self: Robot, *args: Any, **kwargs: Any) -> Any:
        bound = bind(label, sig, aliases, (self,) + args, kwargs)
        bound.apply_defaults()
        a = bound.arguments
        states = [a[n] for n in names]
        for k, n in enumerate(names):
            if states[k] is None and n in optional:
                first = np.asarray(states[0])
                states[k] = np.zeros(first.shape, dtype=first.dtype if first.dtype.kind == "f" else float)
        return getattr(self._c, name)(*states, {o: a[o] for o in options})

    method.__name__ = name
    method.__qualname__ = f"{cls.__name__}.{name}"
    method.__signature__ = sig  # type: ignore[attr-defined]
    u = cls._units
    shape = "one state (3,) or N states (N, 3)"
    opts = "; options: " + ", ".join(f"{o}={cls._defaults[o]!r}" for o in options) if options else ""
    method.__doc__ = (f"{returns.format(**u)}.\n\nInputs: " + ", ".join(names) + f", each {shape}; "
                      f"the result has the matching leading shape{opts}.\n"
                      "Raises ValueError naming the argument and the first bad row (unreachable, singular, "
                      "non-finite).")
    return method
