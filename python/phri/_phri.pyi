"""
libphri: the robot, movement primitives and intent inference (pHRIP), assessment
"""
from __future__ import annotations
import numpy
import typing
__all__: list[str] = ['Dmp', 'DmpParameters', 'GaussianProcess', 'ParseError', 'Phrip', 'Robot', 'SeKernel', 'damped_least_squares', 'evaluate_intent', 'fit_fitts_law', 'fit_gaussian_process', 'hand_load', 'index_of_difficulty', 'learn_dmp', 'lwss', 'rmse_lwss_buffer', 'rollout_dmp', 'simulate_admittance']
class ParseError(ValueError):
    pass
class Robot:
    """
    A serial arm from a URDF, base link to tip link.
    """
    @staticmethod
    def load(path: str, base_link: str = 'base', tip_link: str = 'right_hand') -> Robot:
        """
        Reads the chain from a URDF file.
        """
    def endpoint_pose(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        The tip frame in the world: a 4 × 4 homogeneous transform.
        """
    def inverse_dynamics(self, q: numpy.ndarray, v: numpy.ndarray, a: numpy.ndarray) -> numpy.ndarray:
        """
        Joint torques by recursive Newton–Euler, gravity included.
        """
    def jacobian(self, q: numpy.ndarray) -> numpy.ndarray:
        """
        The tip origin's geometric Jacobian, world-aligned: 6 × joints, linear velocity rows first, then angular.
        """
    @property
    def joint_limits(self) -> numpy.ndarray:
        """
        joints × (lower, upper), rad or m
        """
    @property
    def joint_names(self) -> list[str]:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def num_joints(self) -> int:
        ...
class DmpParameters:
    """
    DMP settings (thesis eq 2.17–2.24); tau and D default to LaiTau(samples) and K/4.
    """
    D: float | None
    K: float
    alpha: float
    num_basis: int
    rate: float
    tau: float | None
    width: float
    def __init__(self, alpha: float = 0.8, num_basis: int = 30, width: float = 0.55, rate: float = 100.0, tau: float | None = None, K: float = 80.0, D: float | None = None) -> None:
        ...
class Dmp:
    """
    A learned DMP: its tau, K, D and weights (basis functions × DoF).
    """
    @property
    def D(self) -> float:
        ...
    @property
    def K(self) -> float:
        ...
    @property
    def forcing(self) -> numpy.ndarray:
        """
        The forcing term learning fitted (samples × DoF).
        """
    @property
    def tau(self) -> float:
        ...
    @property
    def weights(self) -> numpy.ndarray:
        ...
class Phrip:
    """
    Interaction Primitives and pHRIP over demonstrations of (positions, forces) on one clock.
    """
    def __init__(self, demonstrations: list[tuple[numpy.ndarray, numpy.ndarray]], dmp: DmpParameters = ..., learner: str = 'least-squares', force_samples: int = 100, ridge: float = 1e-06, rollout_samples: int = 0) -> None:
        """
        demonstrations: a list of (positions samples × DoF, forces samples × force DoF) pairs.
        """
    def infer(self, positions: numpy.ndarray, forces: numpy.ndarray, reference: numpy.ndarray, observation: str = 'force', noise_variance: float = 1.0, trajectory_variance: float = -1.0, goal: numpy.ndarray | None = None) -> dict:
        """
        From the first samples of a new interaction (positions, forces on one clock) and a reference for the phase: the posterior mean θ, the phase, and the trajectory it generates (continuing at continuation_start). observation: 'force', 'trajectory' or 'force+trajectory'.
        """
    def trajectory(self, theta: numpy.ndarray, start: numpy.ndarray) -> numpy.ndarray:
        """
        The DMP rollout of θ from `start`.
        """
    @property
    def num_dof(self) -> int:
        ...
    @property
    def num_force_dof(self) -> int:
        ...
    @property
    def prior_mean(self) -> numpy.ndarray:
        """
        μ_θ of the demonstrations (eq 4.4).
        """
class SeKernel:
    """
    Squared-exponential kernel: σ_f² exp(−|a − b|² / 2ℓ²), with noise σ_n².
    """
    length_scale: float
    noise_variance: float
    signal_variance: float
    def __init__(self, signal_variance: float = 1.0, length_scale: float = 1.0, noise_variance: float = 0.1) -> None:
        ...
class GaussianProcess:
    """
    GP regression with an SE kernel (X: samples × inputs, y: samples).
    """
    def __init__(self, X: numpy.ndarray, y: numpy.ndarray, kernel: SeKernel) -> None:
        ...
    def predict(self, Xs: numpy.ndarray) -> tuple:
        """
        Mean and latent variance at the rows of Xs (add the kernel's noise variance for y).
        """
    @property
    def kernel(self) -> SeKernel:
        ...
    @property
    def log_marginal_likelihood(self) -> float:
        ...
def damped_least_squares(jacobian: numpy.ndarray, xdot: numpy.ndarray, damping: float = 0.1) -> numpy.ndarray:
    """
    q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ẋ for a 6-D endpoint twist (linear first, then angular, in the world).
    """
def evaluate_intent(task: str = 'two-targets', fractions: list[float] = [0.1, 0.2, 0.3, 0.5], train_per_label: int = 45, test_per_label: int = 14, seed: int = 1, cv_folds: int = 3, thesis_protocol: bool = True) -> list:
    """
    phri-mp evaluate (docs/intent_evaluation.md): IP, pHRIP (force) and pHRIP (force + trajectory) against the prior mean on generated trials of a task ('two-targets' or 'obstacle'), each method's σ² cross-validated; one dict per method and observed fraction with the per-test-trial continuation RMSE and DTW (m). Deterministic for a seed.
    """
def fit_fitts_law(index_of_difficulty: numpy.ndarray, movement_time: numpy.ndarray) -> dict:
    """
    Least-squares MT = a + b·ID, with r², the slope's p and standard error.
    """
def fit_gaussian_process(X: numpy.ndarray, y: numpy.ndarray, start: SeKernel = ..., restarts: int = 5) -> GaussianProcess:
    """
    Hyper-parameters by maximum marginal likelihood (projected BFGS from `start` and `restarts` seeded starts).
    """
def hand_load(robot: Robot, handle: str, robot_time: numpy.ndarray, joints: numpy.ndarray, wrench_time: numpy.ndarray, readings: numpy.ndarray, segment: bool = False) -> dict:
    """
    phri-robot hand-load: the load on the hand (force, point of application, torque about it; world frame) at each robot sample, from the robot's joints (samples × joints) and the F/T readings (samples × 6, sensor frame) on their own clock, through the handle's dynamics (a handle .json). segment: keep only the movement (2.5 cm/s rule).
    """
def index_of_difficulty(distance: float, width: float) -> float:
    """
    Fitts' index of difficulty, bits.
    """
def learn_dmp(positions: numpy.ndarray, parameters: DmpParameters = ..., learner: str = 'lai') -> Dmp:
    """
    Learns a DMP from a demonstration (samples × DoF): the reference code's per-basis ratio ('lai') or least squares.
    """
def lwss(path: numpy.ndarray, model: numpy.ndarray, z_normalise: bool = True) -> dict:
    """
    LWSS of a path (samples × DoF) against a model path, with its RMSE and DTW distance (phri-assess lwss; z_normalise=False: --raw).
    """
def rmse_lwss_buffer(buffer: list[numpy.ndarray], model: numpy.ndarray, z_normalise: bool = True) -> float:
    """
    The buffer score g(W, c) of several paths against one model.
    """
def rollout_dmp(dmp: Dmp, num_samples: int, observation: numpy.ndarray, goal: numpy.ndarray, tau: float | None = None, K: float | None = None, D: float | None = None) -> dict:
    """
    num_samples from an observed prefix (at least 2 samples × DoF) towards goal.
    """
def simulate_admittance(robot: Robot, q0: numpy.ndarray, wrenches: numpy.ndarray, gain: numpy.ndarray | None = None, damping: float = 0.1, dt: float = 0.01, velocity_fraction: float = 1.0) -> numpy.ndarray:
    """
    phri-robot admittance: the joints (steps + 1 × joints) under admittance control from q0, one wrench (fx, fy, fz, tx, ty, tz in the world) per control step; gain: the diagonal of K_a (default 0.025 m/(N s) on forces, 0 on torques).
    """
