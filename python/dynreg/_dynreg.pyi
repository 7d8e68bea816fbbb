# Type stubs of the extension module dynreg._dynreg (python/src/). Kept in step with the binding
# by tests/python/test_api.py: every public name and method there must be here, and back.
from fractions import Fraction
from os import PathLike
from typing import Any, Mapping, Optional, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, bytes, PathLike[str]]
_Array = npt.ArrayLike  # float64 (integers are converted), shape (len,) or (B, len)
_Out = npt.NDArray[np.float64]

class Error(Exception):
    """Base class of dynreg's errors."""

class RobotFileError(Error):
    """The robot file is bad; the message is the CLI's 'file:line:column: what is wrong'."""

class LoadError(Error):
    """The robot could not be compiled or loaded (no cache folder, compiler failure, dlopen)."""

class DataError(Error, ValueError):
    """A joint log for identification is bad; for a CSV the message is the CLI's 'file:line:column: ...'."""

class IdentificationWarning(UserWarning):
    """identify(): a base parameter is badly excited by the data (its estimate is unreliable)."""

class _OpCount(TypedDict):
    mul: int
    add: int
    calls: int

class _FunctionOps(TypedDict):
    before: _OpCount
    after: _OpCount

class _JointLimits(TypedDict):
    name: str
    position: Optional[tuple[float, float]]
    velocity: Optional[float]
    acceleration: Optional[float]
    effort: Optional[float]

class RobotInfo(TypedDict):
    name: str
    file: str
    dof: int
    num_standard_parameters: int
    num_base_parameters: int
    standard_parameter_names: list[str]
    base_parameter_names: list[str]
    declared: bool
    base_parameter_definitions: list[str]
    P: list[list[Union[Fraction, str]]]
    P_float: _Out
    unidentifiable: list[str]
    decision: str
    samples: int
    operation_counts: dict[str, _FunctionOps]
    seconds: dict[str, float]
    not_emitted: dict[str, str]  # C ABI function -> why the robot has none (e.g. task_regressor)
    joint_limits: list[_JointLimits]
    snaps: list[str]  # decimals taken as exact values
    chain: Optional[tuple[str, str]]  # URDF: the base and tip links
    warnings: list[str]

class Robot:
    """A robot loaded with dynreg.load(): every function of the C ABI as a method on NumPy arrays,
    single (len,) or batched (B, len); a batched call returns outputs with a leading B. Sizes:
    n = dof, p = base parameters, N = standard parameters. out=: write into (and return) that
    C-contiguous float64 array of the result's shape instead of a new one."""

    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def num_base_parameters(self) -> int: ...
    @property
    def num_standard_parameters(self) -> int: ...
    @property
    def base_parameter_names(self) -> list[str]: ...
    @property
    def standard_parameter_names(self) -> list[str]: ...
    @property
    def file(self) -> str: ...
    @property
    def chain(self) -> Optional[tuple[str, str]]: ...
    @property
    def library_path(self) -> str: ...
    @property
    def compiled_now(self) -> bool: ...
    @property
    def has_task_functions(self) -> bool: ...
    def regressor(self, q: _Array, qd: _Array, sigma: _Array, sigmad: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Slotine-Li regressor Y(q, qd, sigma, sigmad): (n, p), or (B, n, p)."""
    def regressor_id(self, q: _Array, qd: _Array, qdd: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Inverse-dynamics regressor Y(q, qd, qd, qdd): (n, p), or (B, n, p)."""
    def regressor_std(self, q: _Array, qd: _Array, sigma: _Array, sigmad: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Slotine-Li regressor in the standard parameters: (n, N), or (B, n, N)."""
    def inverse_dynamics(self, q: _Array, qd: _Array, qdd: _Array, pi: _Array, *, out: Optional[_Out] = None) -> _Out:
        """tau = Y(q, qd, qd, qdd) pi: (n,), or (B, n)."""
    def regressor_times(self, q: _Array, qd: _Array, sigma: _Array, sigmad: _Array, pi: _Array, *, out: Optional[_Out] = None) -> _Out:
        """tau = Y(q, qd, sigma, sigmad) pi without forming Y: (n,), or (B, n)."""
    def regressor_transpose_times(self, q: _Array, qd: _Array, sigma: _Array, sigmad: _Array, v: _Array, *, out: Optional[_Out] = None) -> _Out:
        """w = Y(q, qd, sigma, sigmad)^T v without forming Y: (p,), or (B, p)."""
    def base_parameters(self, theta: _Array, *, out: Optional[_Out] = None) -> _Out:
        """pi = P theta: (p,), or (B, p)."""
    def mass_matrix(self, q: _Array, pi: _Array, *, out: Optional[_Out] = None) -> _Out:
        """B(q): (n, n), or (B, n, n)."""
    def coriolis_matrix(self, q: _Array, qd: _Array, pi: _Array, *, out: Optional[_Out] = None) -> _Out:
        """C(q, qd) from the Christoffel symbols: (n, n), or (B, n, n)."""
    def gravity(self, q: _Array, pi: _Array, *, out: Optional[_Out] = None) -> _Out:
        """g(q): (n,), or (B, n)."""
    def position(self, q: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Origin of the last frame in frame 0: (3,), or (B, 3)."""
    def jacobian(self, q: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Position Jacobian: (3, n), or (B, 3, n)."""
    def jacobian_dot_times(self, q: _Array, qd: _Array, v: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Jdot(q, qd) v: (3,), or (B, 3)."""
    def geometric_jacobian(self, q: _Array, *, out: Optional[_Out] = None) -> _Out:
        """Rows 0-2 linear, 3-5 angular velocity: (6, n), or (B, 6, n)."""
    def nominal_standard_parameters(self, *, out: Optional[_Out] = None) -> _Out:
        """The robot file's standard parameters theta: (N,)."""
    def task_regressor(self, q: _Array, qd: _Array, r: _Array, rd: _Array, min_abs_det: float, *,
                       out: Optional[_Out] = None) -> tuple[_Out, Union[int, npt.NDArray[np.int32]]]:
        """Y_x = J^-T Y(q, qd, J^-1 r, J^-1 (rd - Jdot J^-1 r)): ((n, p), status) or ((B, n, p), (B,)).
        Status 1 where |det J| < min_abs_det > 0 (output NaN there, or untouched with out=). Only if
        has_task_functions (n = 3 or 6); dynreg.Error otherwise."""
    def task_velocity(self, q: _Array, r: _Array, min_abs_det: float, *,
                      out: Optional[_Out] = None) -> tuple[_Out, Union[int, npt.NDArray[np.int32]]]:
        """sigma = J^-1 r: ((n,), status) or ((B, n), (B,)); status as task_regressor."""
    def stacked_regressor_id(self, q: _Array, qd: _Array, qdd: _Array) -> _Out:
        """Inverse-dynamics regressors of B samples stacked: (B*n, p)."""

def load(path: _Path, *, base: Optional[str] = None, tip: Optional[str] = None, cache_dir: Union[_Path, None] = None,
         compiler: Union[str, None] = None) -> Robot:
    """Generate (cached by the file's SHA-256 and the dynreg version), compile and load a robot file."""

def default_cache_dir() -> str:
    """$XDG_CACHE_HOME/dynreg, else $HOME/.cache/dynreg."""

def info(path: _Path, *, base: Optional[str] = None, tip: Optional[str] = None) -> RobotInfo:
    """What `dynreg info` prints, as data (base-parameter definitions, the exact P, op counts)."""

def generate(path: _Path, out_dir: _Path, *, base: Optional[str] = None, tip: Optional[str] = None) -> list[str]:
    """Write <robot>.h, .cpp, .hpp into out_dir as `dynreg generate` does; returns their paths."""

class Excitation(TypedDict):
    t: _Out  # (S,)
    q: _Out  # (S, n), and qd, qdd
    qd: _Out
    qdd: _Out
    condition_number: float
    evaluations: int
    harmonics: int
    base_frequency: float
    duration: float
    rate: float
    offsets: _Out  # (n,)
    a: _Out  # (n, harmonics): the Fourier coefficients (identify/fourier.hpp)
    b: _Out

class JointLog(TypedDict):
    t: _Out  # (S,)
    q: _Out  # (S, n)
    tau: _Out  # (S, n)

_Log = Union[_Path, Mapping[str, Any]]  # a CSV path, or {"t", "q", "tau"[, "qd", "qdd"]} of arrays

def excite(robot: Robot, *, duration: Optional[float] = None, harmonics: int = 5, base_frequency: float = 0.1,
           rate: float = 1000.0, evaluations: int = 3000, seed: int = 1, output: Optional[_Path] = None) -> Excitation:
    """`dynreg excite`: a Fourier excitation trajectory minimizing cond(W) within the robot file's limits."""

def simulate(robot: Robot, trajectory: Union[_Path, Mapping[str, Any]], *, pi: Optional[_Array] = None,
             torque_noise: Union[float, _Array, None] = None, encoder_bits: Optional[int] = None, seed: int = 7,
             output: Optional[_Path] = None) -> JointLog:
    """`dynreg simulate`: the arm tracking the trajectory, logged with encoder quantization and torque noise."""

def identify(robot: Robot, data: _Log, validate: Optional[_Log] = None, *,
             columns: Union[str, Mapping[str, str], None] = None, cutoff_hz: float = 5.0, reversal_velocity: float = 0.1,
             output: Optional[_Path] = None, robot_out: Optional[_Path] = None,
             plot: Optional[_Path] = None) -> dict[str, Any]:
    """`dynreg identify`: result.json's content (vectors as arrays) plus 'covariance', 'excitation',
    'warnings' and 'regression'; output= also writes result.json, the robot file and the plot."""
